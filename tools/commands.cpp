// The list of knot's subcommands, in the order `knot --help` shows them.
#include "tools/commands.hpp"

namespace knot::cli {

void register_commands(CLI::App& app, Registry& registry) {
    add_play_command(app, registry);
    add_render_command(app, registry);
    add_plot_command(app, registry);
    add_tracks_command(app, registry);
    add_spline_command(app, registry);
    add_bench_command(app, registry);
}

} // namespace knot::cli
