// The thin main() of every application: parse the command line, run, turn errors into a status.
#pragma once

#include <boost/program_options.hpp>
#include <functional>
#include <string>

#include "io/CommandLineOptions.hpp"

namespace pendular::io {

/// Runs an application body between command-line parsing and error reporting, so that main() is
/// one line. Exit status: 0 on success or after --help/--version; 2 for an InputError (bad
/// command line or case, reported before any step runs); 1 for any other exception. Errors are
/// printed to stderr as "<appName>: error: <message>". A run stopped by SIGINT/SIGTERM
/// (io::Interrupted) exits with 128 + signal; a run whose state diverged (io::Diverged) with 3.
/// Calls returnFreedMemoryToSystem() first.
int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description,
                   const std::function<void(const CommandLineOptions&)>& body);

/// The same with the optional common options of features (--restart, --dry-run).
int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description, const CommandLineFeatures& features,
                   const std::function<void(const CommandLineOptions&)>& body);

/// The same for a tool with options of its own (see CommandLine::parse).
int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description,
                   const boost::program_options::options_description& extra,
                   const std::function<void(const CommandLineOptions&,
                                            const boost::program_options::variables_map&)>& body);

/// The same with tool-specific options and optional common ones.
int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description,
                   const boost::program_options::options_description& extra,
                   const CommandLineFeatures& features,
                   const std::function<void(const CommandLineOptions&,
                                            const boost::program_options::variables_map&)>& body);

/// Runs body and turns what it throws into a message on stderr and an exit status, as
/// runApplication does (2 for InputError, 128 + signal for Interrupted, 3 for Diverged, 1
/// otherwise); returns
/// body's status when it returns. For tools that parse their own command line. Keeps HDF5 quiet
/// for the process (pendular's messages carry HDF5's reasons; H5ErrorScope::quietProcess).
int runGuarded(const std::string& appName, const std::function<int()>& body);

/// Makes the C library hand large freed blocks back to the system (a fixed mmap threshold of
/// 256 KiB). glibc otherwise raises its threshold to the largest block freed so far, after which
/// the working arrays a neighbour-list build allocates and frees (several MB at 10⁵ particles;
/// the list's own arrays keep their storage) come from the heap and stay resident. Called by
/// runApplication; for a main() of its own (e.g. the benchmark).
void returnFreedMemoryToSystem();

}  // namespace pendular::io
