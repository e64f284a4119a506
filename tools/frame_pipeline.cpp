// Ordered parallel work with a bounded window.
#include "tools/frame_pipeline.hpp"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace knot::cli {

namespace {

struct Shared {
    std::mutex mutex;
    std::condition_variable slot_ready; // a result landed (or the run stopped)
    std::condition_variable room;       // the window moved on (or the run stopped)
    std::int64_t next = 0;              // the next index a worker claims
    std::int64_t consumed = 0;          // items handed to the sink
    bool stop = false;
    std::exception_ptr error;
    std::vector<std::optional<std::vector<std::uint8_t>>> slots; // index % window
};

} // namespace

void run_ordered(int jobs, std::int64_t count, int window, const PipelineWork& work,
                 const PipelineSink& sink) {
    if (jobs < 1) jobs = 1;
    if (window < 1) window = 1;
    Shared sh;
    sh.slots.resize(static_cast<std::size_t>(window));
    auto slot = [&](std::int64_t index) -> std::optional<std::vector<std::uint8_t>>& {
        return sh.slots[static_cast<std::size_t>(index % window)];
    };
    auto fail = [&](std::exception_ptr e) {
        // Called with the mutex held.
        if (!sh.error) sh.error = e;
        sh.stop = true;
        sh.slot_ready.notify_all();
        sh.room.notify_all();
    };

    auto worker = [&](int id) {
        while (true) {
            std::int64_t index = 0;
            {
                std::unique_lock lock(sh.mutex);
                sh.room.wait(lock, [&] {
                    return sh.stop || sh.next >= count || sh.next < sh.consumed + window;
                });
                if (sh.stop || sh.next >= count) return;
                index = sh.next++;
            }
            try {
                std::vector<std::uint8_t> bytes = work(id, index);
                std::lock_guard lock(sh.mutex);
                slot(index) = std::move(bytes);
                sh.slot_ready.notify_all();
            } catch (...) {
                std::lock_guard lock(sh.mutex);
                fail(std::current_exception());
                return;
            }
        }
    };

    std::vector<std::thread> threads;
    threads.reserve(static_cast<std::size_t>(jobs));
    for (int i = 0; i < jobs; ++i)
        threads.emplace_back(worker, i);

    for (std::int64_t index = 0; index < count; ++index) {
        std::vector<std::uint8_t> bytes;
        {
            std::unique_lock lock(sh.mutex);
            sh.slot_ready.wait(lock, [&] { return sh.stop || slot(index).has_value(); });
            if (sh.stop) break;
            bytes = std::move(*slot(index));
            slot(index).reset();
        }
        try {
            sink(index, bytes);
        } catch (...) {
            std::lock_guard lock(sh.mutex);
            fail(std::current_exception());
            break;
        }
        std::lock_guard lock(sh.mutex);
        ++sh.consumed;
        sh.room.notify_all();
    }
    for (auto& t : threads)
        t.join();
    if (sh.error) std::rethrow_exception(sh.error);
}

} // namespace knot::cli
