// The `knot` command: one CLI11 app, one subcommand per file (cmd_*.cpp).
#include "splines/shown_path.hpp"
#include "tools/commands.hpp"
#include "tools/interrupt.hpp"
#include "tools/track_source.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace {

#if defined(KNOT_HAVE_PLAYER)
constexpr const char* kVersion = "knot " KNOT_VERSION " (with the SDL2 player)";
#else
constexpr const char* kVersion = "knot " KNOT_VERSION " (without the SDL2 player)";
#endif

// The deepest subcommand the command line chose (`tracks check`), or app.
const CLI::App& chosen_app(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands())
        if (sub->parsed()) return chosen_app(*sub);
    return app;
}

// "knot tracks check": the chosen command's full name, for the hint after a usage error.
std::string chosen_command(const CLI::App& app) {
    std::string name;
    for (const CLI::App* at = &chosen_app(app); at != nullptr; at = at->get_parent())
        name = at->get_name() + (name.empty() ? "" : " " + name);
    return name;
}

// CLI11 says "A subcommand is required" for `knot tracks`, `knot rendr` and
// `knot --bogus`: say which commands there are, or which word is no command
// or no option.
std::string usage_message(const CLI::App& app, const CLI::ParseError& e) {
    const CLI::App& at = chosen_app(app);
    const std::string what = e.what();
    // CLI11's own words for a command's flags, in knot's: the first word
    // that is no option of the command (also when a required argument is
    // missing too: the typo is the news), and a flag left without its value.
    std::vector<std::string> extra = at.remaining();
    extra.erase(std::remove(extra.begin(), extra.end(), "--"), extra.end()); // the separator
    const bool extras = dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr;
    const bool required = dynamic_cast<const CLI::RequiredError*>(&e) != nullptr;
    const bool option_first = !extra.empty() && extra[0].rfind('-', 0) == 0;
    if (option_first && (extras || required)) return "unknown option '" + extra[0] + "'";
    if (extras && !extra.empty()) return "unexpected argument '" + extra[0] + "'";
    // After "--" CLI11 keeps the words to itself: "...not expected: y x",
    // the first given last.
    if (extras && what.find("not expected: ") != std::string::npos)
        return "unexpected argument '" + what.substr(what.find_last_of(' ') + 1) + "'";
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr) {
        const std::size_t colon = what.find(": ");
        const std::string flag = what.substr(0, colon);
        if (colon != std::string::npos && what.ends_with(" missing"))
            return flag + " needs a value";
        if (colon != std::string::npos && what.find("At Most 1 required") != std::string::npos)
            return flag + " given more than once";
        constexpr std::string_view kOverride = " was given a disallowed flag override";
        if (what.ends_with(kOverride))
            return "--" + what.substr(0, what.size() - kOverride.size()) + " takes no value";
    }
    if (required && what.ends_with(" is required") && what.rfind('-', 0) != 0 &&
        what.rfind("A subcommand", 0) != 0)
        return "missing <" + what.substr(0, what.size() - 12) + ">";
    if (at.get_require_subcommand_min() == 0 || what.rfind("A subcommand", 0) != 0) return what;
    std::string names;
    for (const CLI::App* sub : at.get_subcommands({}))
        names += (names.empty() ? "" : ", ") + sub->get_name();
    if (extra.empty()) return chosen_command(app) + " needs a command: one of " + names;
    return "unknown command '" + extra[0] + "' (one of " + names + ")";
}

// Every write error fails the command, stdout's included: a status of 0 is
// only returned once everything printed has really been written.
int finish(int status) {
    errno = 0;
    const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
    if (!failed) return status;
    const int err = errno != 0 ? errno : EIO;
    std::fprintf(stderr, "knot: cannot write stdout: write failed: %s\n", std::strerror(err));
    return status == 0 ? 1 : status;
}

// Help and version text through stdio (CLI11 writes to std::cout with
// std::endl, whose failed flush would hide the reason from finish()).
int print_exit(const CLI::App& app, const CLI::Error& e) {
    std::ostringstream out, err;
    const int status = app.exit(e, out, err);
    std::fputs(out.str().c_str(), stdout);
    std::fputs(err.str().c_str(), stderr);
    return status;
}

// A flag takes no value: `--quick=0` would run the whole bench, `--json=2`
// print JSON. Refused for every flag of every command alike.
void refuse_flag_values(CLI::App& app) {
    for (CLI::App* sub : app.get_subcommands({}))
        refuse_flag_values(*sub);
    for (CLI::Option* opt : app.get_options())
        if (opt->nonpositional() && opt->get_expected_max() == 0) opt->disable_flag_override();
}

// An empty value is never "not given": `--tracks ""` or `tracks check ""` is a
// mistake (an unset shell variable, most often), not a request for the default.
void refuse_empty_values(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands())
        if (sub->parsed()) refuse_empty_values(*sub);
    for (const CLI::Option* opt : app.get_options()) {
        if (opt->count() == 0) continue;
        for (const std::string& value : opt->results())
            if (value.empty()) {
                const std::string name = opt->get_name(false, true);
                throw knot::cli::UsageError("empty value for " +
                                            (opt->nonpositional() ? name : "<" + name + ">"));
            }
    }
}

int usage_error(const CLI::App& app, const char* what) {
    std::fprintf(stderr, "knot: %s (see %s --help)\n", knot::one_line(what).c_str(),
                 chosen_command(app).c_str());
    return 2;
}

int run(int argc, char** argv) {
    CLI::App app{"knot: a 320x200 fixed-point demo engine driven by spline tracks", "knot"};
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Show help for every command");
    app.set_version_flag("--version", kVersion);
    knot::cli::Registry registry;
    knot::cli::register_commands(app, registry);
    refuse_flag_values(app);
    if (argc <= 1) {
        // A bare `knot`: what it is and what it can do, not just "a subcommand is required".
        std::printf("%s\n\n%s", kVersion, app.help().c_str());
        return 0;
    }
    try {
        // "--out=" is an empty value (CLI11 would take the next word for it),
        // refused like --out "" (refuse_empty_values).
        std::vector<std::string> args;
        for (int i = argc - 1; i >= 1; --i) {
            const std::string a = argv[i];
            const bool empty_value = a.size() > 3 && a.rfind("--", 0) == 0 && a.back() == '=' &&
                                     a.find('=') == a.size() - 1;
            if (empty_value) {
                args.push_back("");
                args.push_back(a.substr(0, a.size() - 1));
            } else {
                args.push_back(a);
            }
        }
        app.parse(args); // CLI11 takes them last first
    } catch (const CLI::CallForHelp& e) {
        return print_exit(app, e);
    } catch (const CLI::CallForAllHelp& e) {
        return print_exit(app, e);
    } catch (const CLI::CallForVersion& e) {
        return print_exit(app, e);
    } catch (const CLI::ParseError& e) {
        // One line, one convention for every bad flag: exit status 2.
        return usage_error(app, usage_message(app, e).c_str());
    }
    try {
        refuse_empty_values(app);
        return registry.run();
    } catch (const knot::cli::UsageError& e) {
        return usage_error(app, e.what());
    } catch (const knot::cli::TracksFailed& e) {
        if (*e.what() != '\0') std::fprintf(stderr, "knot: %s\n", knot::one_line(e.what()).c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "knot: %s\n", knot::one_line(e.what()).c_str());
        return 1;
    }
}

// A closed stdin, stdout or stderr (`2>&-`) would be the number of the next
// file knot opens, and what it prints would land in that file (notes in a
// .track file). Each is held by /dev/null opened the wrong way round: a
// print to it still fails (EBADF, reported for stdout), and no output takes
// its number.
void hold_closed_standard_streams() {
    for (int fd = 0; fd <= 2; ++fd) {
        if (::fcntl(fd, F_GETFD) >= 0 || errno != EBADF) continue;
        const int held = ::open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
        if (held > fd) {
            ::dup2(held, fd);
            ::close(held);
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    hold_closed_standard_streams();
    knot::cli::remove_temporaries_on_stop_signals();
    // A closed pipe is a write error to report ("write failed: Broken pipe",
    // exit 1, temporaries removed), not a silent death by SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    // Likewise a file over the size limit (ulimit -f, a full quota's cousin):
    // the write fails with EFBIG and is reported, instead of SIGXFSZ killing
    // knot with a temporary file left behind. ffmpeg inherits this and
    // reports the failed write itself.
    std::signal(SIGXFSZ, SIG_IGN);
    return finish(run(argc, argv));
}
