// plotSeries: PNG plots of a run's postProcessing/series.csv via gnuplot.
//
// Writes a gnuplot script (pngcairo terminal) next to the PNGs and runs `gnuplot <script>`:
// one PNG per quantity against strain (or time), by default the scaled fluxes qcondStar and
// qconvStar, Zc, Zb and pcStar, as far as the series has them. Tables of many runs (a sweep, a
// curve per run) are plotSweep's.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "io/Application.hpp"
#include "io/CommandLine.hpp"
#include "io/GnuplotScript.hpp"
#include "io/InputError.hpp"
#include "io/SeriesReader.hpp"

namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;
using pendular::io::GnuplotScript;
using pendular::io::InputError;
using pendular::io::SeriesReader;

constexpr const char* appName = "plotSeries";

/// The quantities plotted by default, with their axis labels.
const std::vector<std::pair<std::string, std::string>>& defaultQuantities() {
    static const std::vector<std::pair<std::string, std::string>> table = {
        {"qcondStar", "q*_cond (scaled conductive flux)"},
        {"qconvStar", "q*_conv (scaled convective flux)"},
        {"Zc", "Z_c (contacts per particle)"},
        {"Zb", "Z_b (liquid bridges per particle)"},
        {"pcStar", "p_c* = p_c d_p / k_n"},
    };
    return table;
}

std::string axisLabel(const std::string& column) {
    for (const auto& [name, label] : defaultQuantities()) {
        if (name == column) return label;
    }
    if (column == "time") return "time [s]";
    if (column == "strain") return "strain";
    return column;
}

struct Options {
    fs::path caseDir = ".";
    std::string columns;
    std::optional<std::string> over;
    std::optional<fs::path> outputDir;
    std::string gnuplot = "gnuplot";
    bool scriptOnly = false;
};

const char* usage =
    "Usage: plotSeries [--case DIR] [--columns a,b,...] [--over COLUMN] [--output-dir DIR]\n";

std::optional<Options> parse(int argc, char** argv) {
    po::options_description series("Options: plots of DIR/postProcessing/series.csv", 100, 50);
    // clang-format off
    series.add_options()
        ("case", po::value<std::string>()->default_value(".")->value_name("DIR"),
         "case directory")
        ("columns", po::value<std::string>()->value_name("a,b,..."),
         "columns to plot, one PNG each (default: those of qcondStar, qconvStar, Zc, Zb, "
         "pcStar present; if none is, every column but time and strain)")
        ("over", po::value<std::string>()->value_name("COLUMN"),
         "x axis (default: strain if present, else time)")
        ("output-dir", po::value<std::string>()->value_name("DIR"),
         "where the PNGs <column>.png and the script plotSeries.gp go "
         "(default: <case>/postProcessing/plots)");
    // clang-format on
    po::options_description options(100, 50);
    options.add(series).add(GnuplotScript::options());

    const auto help = [](const po::options_description& all) {
        std::ostringstream text;
        text
            << usage
            << "\nWrites PNG plots of a run's series with gnuplot's pngcairo terminal. It writes "
               "a\n"
               "gnuplot script next to the PNGs (rerun or edit it with `gnuplot SCRIPT`) and runs\n"
               "it. Tables of many runs (a sweep, a curve per run): plotSweep.\n"
            << all
            << "\nExit status: 0 on success; 2 for bad input (unknown option or column, missing\n"
               "or malformed file, nothing to plot); 1 if gnuplot is missing or fails.\n"
               "\nExamples:\n"
               "  plotSeries --case tutorials/shearFlowLiquid/modelC\n"
               "  plotSeries --case . --columns Zc,Zb --output-dir plots\n";
        return text.str();
    };
    po::variables_map vm;
    if (!pendular::io::CommandLine::storeTool(argc, argv, appName, options, help, vm, std::cout)) {
        return std::nullopt;
    }

    Options o;
    o.caseDir = vm["case"].as<std::string>();
    o.gnuplot = vm["gnuplot"].as<std::string>();
    o.scriptOnly = vm["script-only"].as<bool>();
    if (vm.count("columns") != 0) o.columns = vm["columns"].as<std::string>();
    if (vm.count("over") != 0) o.over = vm["over"].as<std::string>();
    if (vm.count("output-dir") != 0) o.outputDir = fs::path(vm["output-dir"].as<std::string>());
    std::error_code ec;
    if (!fs::is_directory(o.caseDir, ec)) {
        throw InputError("case directory '" + o.caseDir.string() + "' does not exist");
    }
    return o;
}

bool anyFinite(const std::vector<double>& values) {
    return std::any_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

/// "set yrange" for a column: autoscaled, unless every finite value is the same (a frozen bed's
/// Z_c, a zero flux), where gnuplot would warn about an empty range and pick one itself.
std::string yRange(const std::vector<double>& values) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : values) {
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (lo != hi) return "set yrange [*:*]\n";
    const double pad = lo != 0.0 ? 0.01 * std::abs(lo) : 1.0;
    return "set yrange [" + GnuplotScript::number(lo - pad) + ":" +
           GnuplotScript::number(lo + pad) + "]\n";
}

void plotSeriesFile(const Options& o) {
    const SeriesReader series(o.caseDir / "postProcessing" / "series.csv");
    if (series.rows() == 0) {
        throw InputError("series file '" + series.path().string() + "' has no data rows");
    }
    std::string over;
    if (o.over) {
        over = *o.over;
        series.columnIndex(over);
    } else if (series.hasColumn("strain")) {
        over = "strain";
    } else if (series.hasColumn("time")) {
        over = "time";
    } else {
        throw InputError(series.path().string() +
                         " has neither a strain nor a time column; choose the x axis with --over");
    }
    std::vector<std::string> columns;
    if (!o.columns.empty()) {
        columns = series.selectColumns(o.columns);
    } else {
        for (const auto& [name, label] : defaultQuantities()) {
            if (series.hasColumn(name)) columns.push_back(name);
        }
        if (columns.empty()) {
            for (const auto& name : series.columnNames()) {
                if (name != over && name != "time" && name != "strain") columns.push_back(name);
            }
        }
    }
    if (!anyFinite(series.numbers(over))) {
        throw InputError("column '" + over + "' of " + series.path().string() +
                         " has no finite values");
    }
    std::vector<std::string> plotted;
    for (const auto& name : columns) {
        if (anyFinite(series.numbers(name))) {
            plotted.push_back(name);
        } else {
            std::cerr << appName << ": note: column '" << name
                      << "' has no finite values; not plotted\n";
        }
    }
    if (plotted.empty()) {
        throw InputError("nothing to plot in " + series.path().string());
    }

    const fs::path dir = fs::absolute(o.outputDir.value_or(o.caseDir / "postProcessing" / "plots"))
                             .lexically_normal();
    fs::create_directories(dir);
    const fs::path data = fs::absolute(series.path()).lexically_normal();
    const auto xIndex = series.columnIndex(over) + 1;  // gnuplot counts columns from 1

    GnuplotScript script(appName, data.string());
    script.add("set datafile separator comma\nset key off\nset xlabel " +
               GnuplotScript::quoted(axisLabel(over)) + "\n");
    for (const auto& name : plotted) {
        script.setOutput(dir / (name + ".png"));
        script.add("set ylabel " + GnuplotScript::quoted(axisLabel(name)) + "\nset title " +
                   GnuplotScript::quoted(name) + "\n" + yRange(series.numbers(name)) + "plot " +
                   GnuplotScript::quoted(data.string()) + " using " + std::to_string(xIndex) + ":" +
                   std::to_string(series.columnIndex(name) + 1) +
                   " skip 1 with lines linewidth 2\n");
    }
    script.add("unset output\n");
    script.writeAndRun(dir / "plotSeries.gp", o.gnuplot, o.scriptOnly, std::cout);
}

}  // namespace

int main(int argc, char** argv) {
    return pendular::io::runGuarded(appName, [&] {
        const auto options = parse(argc, argv);
        if (options) plotSeriesFile(*options);
        return 0;
    });
}
