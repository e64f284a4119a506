// Pieces of `knot bench`: each measures one thing and returns its figures.
// Timing uses the wall clock, which is fine here: a bench is not a frame.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace knot::bench {

// Runs fn() in batches until `seconds` have passed; returns calls per second.
template <class Fn> double rate(double seconds, long long batch, Fn&& fn) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    long long calls = 0;
    double elapsed = 0;
    do {
        for (long long i = 0; i < batch; ++i) fn();
        calls += batch;
        elapsed = std::chrono::duration<double>(clock::now() - start).count();
    } while (elapsed < seconds);
    return static_cast<double>(calls) / elapsed;
}

// Measures several functions in alternating short rounds and keeps each one's
// best round: a busy machine slows a round, never speeds it up, so the best
// rounds of the contenders are the fairest ratio one run can give.
template <class... Fns> std::vector<double> best_rates(double seconds, int rounds, long long batch,
                                                      Fns&&... fns) {
    std::vector<double> best(sizeof...(Fns), 0.0);
    for (int r = 0; r < rounds; ++r) {
        std::size_t i = 0;
        ((best[i] = std::max(best[i], rate(seconds / rounds, batch, fns)), ++i), ...);
    }
    return best;
}

// A flat list of named figures for one JSON object ("name": number).
using Figures = std::vector<std::pair<std::string, double>>;

struct SplineFigures {
    double precise_evals_per_s = 0;
    double truncating_evals_per_s = 0;
    double float_evals_per_s = 0;
    double precise_vs_float = 0;
};

SplineFigures bench_splines(double seconds);

} // namespace knot::bench
