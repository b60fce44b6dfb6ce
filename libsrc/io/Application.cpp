// The thin main() of every application: parse the command line, run, turn errors into a status.
#include "io/Application.hpp"

#include <malloc.h>

#include <exception>
#include <iostream>

#include "io/CommandLine.hpp"
#include "io/Diverged.hpp"
#include "io/H5ErrorScope.hpp"
#include "io/InputError.hpp"
#include "io/Interrupted.hpp"

namespace pendular::io {

void returnFreedMemoryToSystem() {
#ifdef M_MMAP_THRESHOLD
    mallopt(M_MMAP_THRESHOLD, 256 * 1024);
#endif
}

int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description,
                   const std::function<void(const CommandLineOptions&)>& body) {
    return runApplication(argc, argv, appName, description,
                          boost::program_options::options_description(),
                          [&](const CommandLineOptions& o,
                              const boost::program_options::variables_map&) { body(o); });
}

int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description, const CommandLineFeatures& features,
                   const std::function<void(const CommandLineOptions&)>& body) {
    returnFreedMemoryToSystem();
    return runGuarded(appName, [&] {
        const auto options =
            CommandLine::parse(argc, argv, appName, description, std::cout, features);
        if (options) body(*options);
        return 0;
    });
}

int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description,
                   const boost::program_options::options_description& extra,
                   const std::function<void(const CommandLineOptions&,
                                            const boost::program_options::variables_map&)>& body) {
    return runApplication(argc, argv, appName, description, extra, CommandLineFeatures{}, body);
}

int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description,
                   const boost::program_options::options_description& extra,
                   const CommandLineFeatures& features,
                   const std::function<void(const CommandLineOptions&,
                                            const boost::program_options::variables_map&)>& body) {
    returnFreedMemoryToSystem();
    return runGuarded(appName, [&] {
        boost::program_options::variables_map values;
        const auto options = CommandLine::parse(argc, argv, appName, description, std::cout, extra,
                                                values, features);
        if (options) body(*options, values);
        return 0;
    });
}

int runGuarded(const std::string& appName, const std::function<int()>& body) {
    // pendular reports HDF5's errors in its own one-line messages; HDF5 itself stays quiet,
    // also at exit after a failure (see quietProcess).
    H5ErrorScope::quietProcess();
    try {
        return body();
    } catch (const Interrupted& stop) {
        std::cerr << appName << ": " << stop.what() << '\n';
        return 128 + stop.signal();
    } catch (const Diverged& err) {
        std::cerr << appName << ": error: " << err.what() << '\n';
        return Diverged::exitStatus;
    } catch (const InputError& err) {
        std::cerr << appName << ": error: " << err.what() << '\n';
        return 2;
    } catch (const std::exception& err) {
        std::cerr << appName << ": error: " << err.what() << '\n';
        return 1;
    } catch (...) {
        std::cerr << appName << ": error: unknown exception\n";
        return 1;
    }
}

}  // namespace pendular::io
