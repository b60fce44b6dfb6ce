// The --case/--table options of the tools that read a sweep table, and the paths they give.
#include "io/SweepTablePath.hpp"

#include <string>
#include <system_error>

#include "io/InputError.hpp"

namespace pendular::io {

namespace fs = std::filesystem;
namespace po = boost::program_options;

po::options_description SweepTablePath::options() {
    po::options_description o("Input", 100, 50);
    // clang-format off
    o.add_options()
        ("case", po::value<std::string>()->default_value(".")->value_name("DIR"),
         "case directory: the table is DIR/postProcessing/sweep.csv")
        ("table", po::value<std::string>()->value_name("FILE"),
         "the sweep table (CSV), instead of the one of --case");
    // clang-format on
    return o;
}

fs::path SweepTablePath::table(const po::variables_map& vm) {
    if (vm.count("table") != 0) {
        if (!vm["case"].defaulted()) throw InputError("give --case or --table, not both");
        return vm["table"].as<std::string>();
    }
    const fs::path caseDir = vm["case"].as<std::string>();
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec)) {
        throw InputError("case directory '" + caseDir.string() + "' does not exist");
    }
    return caseDir / "postProcessing" / "sweep.csv";
}

fs::path SweepTablePath::outputFolder(const po::variables_map& vm) {
    const auto file = table(vm);
    return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

}  // namespace pendular::io
