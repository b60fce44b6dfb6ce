// Command-line parsing shared by every application: --case, --set, --restart, --help, --version.
#pragma once

#include <boost/program_options.hpp>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "io/CommandLineOptions.hpp"

namespace pendular::io {

/// Parses the common command line of a pendular application with Boost.Program_options:
///
///   --case DIR                    case directory (default ".")
///   --set section.key=value       override a case-file key (repeatable; a later one wins)
///   --restart                     continue from the checkpoint (CommandLineFeatures::restart)
///   --dry-run                     check the case and describe the run
///   (CommandLineFeatures::dryRun)
///   --help                        print usage and the option list, then stop
///   --version                     print "<app> (pendular <version>)", then stop
///
/// Unknown options, positional arguments, a missing option value and a case directory that does
/// not exist throw InputError. The overrides are passed on unchecked; CaseDictionary::read
/// validates them.
class CommandLine {
public:
    /// Returns the options, or std::nullopt after printing help or the version to out.
    static std::optional<CommandLineOptions> parse(int argc, char** argv,
                                                   const std::string& appName,
                                                   const std::string& description,
                                                   std::ostream& out,
                                                   const CommandLineFeatures& features = {});
    /// The same with tool-specific options (utilities): extra is added to the option list and
    /// its values are stored in extraValues.
    static std::optional<CommandLineOptions> parse(
        int argc, char** argv, const std::string& appName, const std::string& description,
        std::ostream& out, const boost::program_options::options_description& extra,
        boost::program_options::variables_map& extraValues,
        const CommandLineFeatures& features = {});

    /// Stores argv in vm as options allows, strictly: no abbreviated option names (a script's
    /// "--rest" must not silently mean "--restart"), and a stray word (e.g. "app caseDir" where
    /// "--case caseDir" was meant) is named in the error. Any parse error throws InputError
    /// ending in "(see <appName> --help)". For tools with option lists of their own.
    static void store(int argc, char** argv, const std::string& appName,
                      const boost::program_options::options_description& options,
                      boost::program_options::variables_map& vm);

    /// For tools with option lists of their own: adds --help and --version to options, stores
    /// argv as store() does; then on --help prints help(all options), on --version prints
    /// "<appName> (pendular <version>)", and returns false; otherwise returns true.
    static bool storeTool(
        int argc, char** argv, const std::string& appName,
        const boost::program_options::options_description& options,
        const std::function<std::string(const boost::program_options::options_description&)>& help,
        boost::program_options::variables_map& vm, std::ostream& out);
};

}  // namespace pendular::io
