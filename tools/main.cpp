// The `knot` command: one CLI11 app, one subcommand per file (cmd_*.cpp).
#include "tools/commands.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"knot: a 320x200 fixed-point demo engine driven by spline tracks"};
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Show help for every command");
    knot::cli::Registry registry;
    knot::cli::register_commands(app, registry);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line, one convention for every bad flag: exit status 2.
        std::fprintf(stderr, "knot: %s (see knot --help)\n", e.what());
        return 2;
    }
    try {
        return registry.run();
    } catch (const knot::cli::UsageError& e) {
        std::fprintf(stderr, "knot: %s (see knot --help)\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "knot: %s\n", e.what());
        return 1;
    }
}
