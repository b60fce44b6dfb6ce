// The thin main() of every application: parse the command line, run, turn errors into a status.
#include "io/Application.hpp"

#include <exception>
#include <iostream>

#include "io/CommandLine.hpp"
#include "io/InputError.hpp"
#include "io/Interrupted.hpp"

namespace pendular::io {

int runApplication(int argc, char** argv, const std::string& appName,
                   const std::string& description,
                   const std::function<void(const CommandLineOptions&)>& body) {
    try {
        const auto options = CommandLine::parse(argc, argv, appName, description, std::cout);
        if (!options) return 0;
        body(*options);
        return 0;
    } catch (const Interrupted& stop) {
        std::cerr << appName << ": " << stop.what() << '\n';
        return 128 + stop.signal();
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
