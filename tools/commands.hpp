// How the knot subcommands plug into main: each cmd_*.cpp adds its CLI11
// subcommand and the function that runs it when it was chosen.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace knot::cli {

// A bad argument found after parsing (a value CLI11 cannot check): exit status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class Registry {
  public:
    void add(CLI::App* sub, std::function<int()> run) {
        entries_.emplace_back(sub, std::move(run));
    }
    int run() const {
        for (const auto& [sub, fn] : entries_)
            if (sub->parsed()) return fn();
        return 2;
    }

  private:
    std::vector<std::pair<CLI::App*, std::function<int()>>> entries_;
};

void register_commands(CLI::App& app, Registry& registry);

void add_spline_command(CLI::App& app, Registry& registry);
void add_play_command(CLI::App& app, Registry& registry);
void add_render_command(CLI::App& app, Registry& registry);
void add_plot_command(CLI::App& app, Registry& registry);
void add_tracks_command(CLI::App& app, Registry& registry);
void add_tracks_rocket_commands(CLI::App& tracks, Registry& registry);
void add_bench_command(CLI::App& app, Registry& registry);

} // namespace knot::cli
