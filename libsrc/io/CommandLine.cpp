// Command-line parsing shared by every application, with Boost.Program_options.
#include "io/CommandLine.hpp"

#include <boost/program_options.hpp>
#include <system_error>
#include <vector>

#include "core/Version.hpp"
#include "io/InputError.hpp"

namespace pendular::io {

namespace po = boost::program_options;

std::optional<CommandLineOptions> CommandLine::parse(int argc, char** argv,
                                                     const std::string& appName,
                                                     const std::string& description,
                                                     std::ostream& out,
                                                     const CommandLineFeatures& features) {
    po::variables_map unused;
    return parse(argc, argv, appName, description, out, po::options_description(), unused,
                 features);
}

std::optional<CommandLineOptions> CommandLine::parse(
    int argc, char** argv, const std::string& appName, const std::string& description,
    std::ostream& out, const po::options_description& extra, po::variables_map& vm,
    const CommandLineFeatures& features) {
    po::options_description options("Options");
    // clang-format off
    options.add_options()
        ("case", po::value<std::string>()->default_value(".")->value_name("DIR"),
         "case directory (system/, constant/)")
        ("set", po::value<std::vector<std::string>>()->composing()->value_name("section.key=value"),
         "override a case-file key, e.g. --set particles.volumeFraction=0.3 (repeatable)");
    if (features.restart) {
        options.add_options()
            ("restart", po::bool_switch(),
             "continue from checkpoint/state.h5 (only run control may differ from the run that "
             "wrote it)");
    }
    if (features.dryRun) {
        options.add_options()
            ("dry-run", po::bool_switch(),
             "read and check the case, print the derived parameters and the expected cost, "
             "write nothing");
    }
    options.add_options()
        ("help", "print this help and exit")
        ("version", "print the version and exit");
    // clang-format on
    if (!extra.options().empty()) options.add(extra);

    store(argc, argv, appName, options, vm);

    if (vm.count("help") != 0) {
        out << "Usage: " << appName << " [options]\n\n" << description << "\n\n" << options;
        return std::nullopt;
    }
    if (vm.count("version") != 0) {
        out << appName << " (pendular " << pendular::version << ")\n";
        return std::nullopt;
    }

    CommandLineOptions result;
    result.caseDir = vm["case"].as<std::string>();
    if (vm.count("set") != 0) result.overrides = vm["set"].as<std::vector<std::string>>();
    result.restart = features.restart && vm["restart"].as<bool>();
    result.dryRun = features.dryRun && vm["dry-run"].as<bool>();

    std::error_code ec;
    if (!std::filesystem::exists(result.caseDir, ec)) {
        throw InputError("case directory '" + result.caseDir.string() + "' does not exist");
    }
    if (!std::filesystem::is_directory(result.caseDir, ec)) {
        throw InputError("case directory '" + result.caseDir.string() + "' is not a directory");
    }
    return result;
}

void CommandLine::store(int argc, char** argv, const std::string& appName,
                        const po::options_description& options, po::variables_map& vm) {
    try {
        const auto style =
            po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
        // Stray words are caught to name them instead of being dropped.
        po::options_description hidden;
        hidden.add_options()("stray", po::value<std::vector<std::string>>());
        po::options_description known;
        known.add(options).add(hidden);
        po::positional_options_description stray;
        stray.add("stray", -1);
        po::store(
            po::command_line_parser(argc, argv).options(known).positional(stray).style(style).run(),
            vm);
        po::notify(vm);
    } catch (const po::error& err) {
        throw InputError(std::string(err.what()) + " (see " + appName + " --help)");
    }
    if (vm.count("stray") != 0) {
        throw InputError("unexpected argument '" +
                         vm["stray"].as<std::vector<std::string>>().front() +
                         "' (options start with --; see " + appName + " --help)");
    }
}

bool CommandLine::storeTool(int argc, char** argv, const std::string& appName,
                            const po::options_description& options,
                            const std::function<std::string(const po::options_description&)>& help,
                            po::variables_map& vm, std::ostream& out) {
    po::options_description general("General", 100, 50);
    general.add_options()("help", "print this help and exit")("version",
                                                              "print the version and exit");
    po::options_description all(100, 50);
    all.add(options).add(general);
    store(argc, argv, appName, all, vm);
    if (vm.count("help") != 0) {
        out << help(all);
        return false;
    }
    if (vm.count("version") != 0) {
        out << appName << " (pendular " << pendular::version << ")\n";
        return false;
    }
    return true;
}

}  // namespace pendular::io
