// timeSeries: window averages of postProcessing/series.csv (mean, block-averaging error, min, max).
//
// For each chosen column of <case>/postProcessing/series.csv, over the rows whose --over value
// lies in [--from, --to], prints and writes (CSV column,mean,error,samples,min,max) the mean,
// its standard error by block averaging (measure::BlockAverage, as the run summaries use), the
// number of samples, the minimum and the maximum. By default the window starts where the solver's
// own averages start (averageFromStrain/averageFromTime of summary.json).
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "io/Application.hpp"
#include "io/CommandLine.hpp"
#include "io/InputError.hpp"
#include "io/NumberText.hpp"
#include "io/SeriesReader.hpp"
#include "measure/BlockAverage.hpp"

namespace {

namespace po = boost::program_options;
using pendular::io::InputError;

constexpr const char* appName = "timeSeries";

struct Options {
    std::filesystem::path caseDir = ".";
    std::optional<double> from, to;
    std::optional<std::string> over;
    std::string columns;
    std::optional<std::filesystem::path> output;
};

/// Statistics of one column over the window; non-finite values are left out.
struct ColumnStats {
    std::string name;
    double mean = std::numeric_limits<double>::quiet_NaN();
    double error = std::numeric_limits<double>::quiet_NaN();
    std::size_t samples = 0;
    double min = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
};

using pendular::io::exactText;

std::string brief(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

/// Parses the command line; std::nullopt after --help or --version.
std::optional<Options> parse(int argc, char** argv) {
    po::options_description desc("Options", 100, 50);
    // clang-format off
    desc.add_options()
        ("case", po::value<std::string>()->default_value(".")->value_name("DIR"),
         "case directory; reads DIR/postProcessing/series.csv")
        ("from", po::value<double>()->value_name("X"),
         "start of the window, inclusive (default: where the run's averages start, "
         "averageFromStrain or averageFromTime of DIR/postProcessing/summary.json, if that "
         "file gives it for the --over column; else the first row)")
        ("to", po::value<double>()->value_name("Y"),
         "end of the window, inclusive (default: the last row)")
        ("over", po::value<std::string>()->value_name("COLUMN"),
         "column the window is measured in (default: strain if present, else time)")
        ("columns", po::value<std::string>()->value_name("a,b,..."),
         "columns to average (default: every column)")
        ("output", po::value<std::string>()->value_name("FILE"),
         "CSV to write (default: DIR/postProcessing/timeSeries.csv)");
    // clang-format on

    const auto help = [](const po::options_description& all) {
        std::ostringstream text;
        text << "Usage: timeSeries [--case DIR] [--from X] [--to Y] [--over COLUMN]\n"
                "                  [--columns a,b,...] [--output FILE]\n\n"
                "Averages the columns of DIR/postProcessing/series.csv over the rows whose\n"
                "--over value lies in [X, Y]. Per column it prints and writes the mean, its\n"
                "standard error by block averaging (the estimate of summary.json), the number\n"
                "of samples and the minimum and maximum, as CSV with the header\n"
                "column,mean,error,samples,min,max. Non-finite values (nan, inf) are left out\n"
                "of a column's statistics; a column without finite values gets nan and 0 "
                "samples.\nBy default the window is the one the solver averaged over for\n"
                "summary.json; --from 0 takes the whole series.\n\n"
             << all
             << "\nExit status: 0 on success; 2 for bad input (unknown option or column, missing\n"
                "series file, empty window); 1 for any other error (e.g. output not writable).\n"
                "\nExample: timeSeries --case . --from 2 --columns qcondStar,Zc,Zb\n";
        return text.str();
    };
    po::variables_map vm;
    if (!pendular::io::CommandLine::storeTool(argc, argv, appName, desc, help, vm, std::cout)) {
        return std::nullopt;
    }
    Options o;
    o.caseDir = vm["case"].as<std::string>();
    if (vm.count("from") != 0) o.from = vm["from"].as<double>();
    if (vm.count("to") != 0) o.to = vm["to"].as<double>();
    if (vm.count("over") != 0) o.over = vm["over"].as<std::string>();
    if (vm.count("columns") != 0) o.columns = vm["columns"].as<std::string>();
    if (vm.count("output") != 0) o.output = std::filesystem::path(vm["output"].as<std::string>());

    std::error_code ec;
    if (!std::filesystem::is_directory(o.caseDir, ec)) {
        throw InputError("case directory '" + o.caseDir.string() + "' does not exist");
    }
    if (o.from && o.to && *o.from > *o.to) {
        throw InputError("empty window: --from " + exactText(*o.from) + " is after --to " +
                         exactText(*o.to));
    }
    if ((o.from && !std::isfinite(*o.from)) || (o.to && !std::isfinite(*o.to))) {
        throw InputError("--from and --to must be finite numbers");
    }
    return o;
}

/// Where the solver's time averages start in the column over (averageFromStrain for strain,
/// averageFromTime for time), read from <case>/postProcessing/summary.json; empty if the file,
/// or that key in it, is missing or unreadable.
std::optional<double> averagingStart(const std::filesystem::path& caseDir,
                                     const std::string& over) {
    const std::string key = over == "strain" ? "averageFromStrain"
                            : over == "time" ? "averageFromTime"
                                             : "";
    if (key.empty()) return std::nullopt;
    std::ifstream in(caseDir / "postProcessing" / "summary.json");
    if (!in) return std::nullopt;
    const auto doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (!doc.is_object() || !doc.contains(key) || !doc[key].is_number()) return std::nullopt;
    const double v = doc[key].get<double>();
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

void run(const Options& o) {
    const pendular::io::SeriesReader series(o.caseDir / "postProcessing" / "series.csv");
    if (series.rows() == 0) {
        throw InputError("series file '" + series.path().string() + "' has no data rows");
    }
    std::string over;
    if (o.over) {
        over = *o.over;
        series.columnIndex(over);  // throws for an unknown column
    } else if (series.hasColumn("strain")) {
        over = "strain";
    } else if (series.hasColumn("time")) {
        over = "time";
    } else {
        throw InputError(series.path().string() +
                         " has neither a strain nor a time column; choose one with --over");
    }
    const auto names = series.selectColumns(o.columns);

    double from = o.from.value_or(-std::numeric_limits<double>::infinity());
    std::string fromWhere;
    if (!o.from) {
        if (const auto start = averagingStart(o.caseDir, over)) {
            // The solver starts averaging at strain >= averageFrom - 1e-12 on its own step
            // grid; allow the same rounding in the series values.
            from = *start - 1e-9 * std::max(1.0, std::abs(*start));
            fromWhere = " (the averaging window of summary.json)";
        }
    }
    const double to = o.to.value_or(std::numeric_limits<double>::infinity());
    const auto overValues = series.numbers(over);
    std::vector<std::size_t> window;
    for (std::size_t r = 0; r < overValues.size(); ++r) {
        if (overValues[r] >= from && overValues[r] <= to) window.push_back(r);
    }
    if (window.empty()) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (double v : overValues) {
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
        }
        throw InputError("empty window: no row of " + series.path().string() + " has " + over +
                         " in [" + exactText(from) + ", " + exactText(to) + "] (" + over +
                         " runs from " + exactText(lo) + " to " + exactText(hi) + ")");
    }

    std::vector<ColumnStats> stats;
    for (const auto& name : names) {
        const auto values = series.numbers(name);
        pendular::measure::BlockAverage avg;
        ColumnStats s;
        s.name = name;
        for (std::size_t r : window) {
            const double v = values[r];
            if (!std::isfinite(v)) continue;
            avg.add(v);
            s.min = avg.count() == 1 ? v : std::min(s.min, v);
            s.max = avg.count() == 1 ? v : std::max(s.max, v);
        }
        s.samples = avg.count();
        if (s.samples > 0) {
            s.mean = avg.mean();
            s.error = avg.error();
        }
        stats.push_back(s);
    }

    const auto output = o.output.value_or(o.caseDir / "postProcessing" / "timeSeries.csv");
    if (output.has_parent_path()) std::filesystem::create_directories(output.parent_path());
    std::ofstream out(output, std::ios::out | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + output.string());
    out << "column,mean,error,samples,min,max\n";
    for (const auto& s : stats) {
        out << s.name << ',' << exactText(s.mean) << ',' << exactText(s.error) << ',' << s.samples
            << ',' << exactText(s.min) << ',' << exactText(s.max) << '\n';
    }
    out.close();
    if (!out) throw std::runtime_error("cannot write " + output.string());

    std::cout << appName << ": " << window.size() << " rows of " << series.path().string()
              << " with " << over << " in [" << brief(overValues[window.front()]) << ", "
              << brief(overValues[window.back()]) << "]" << fromWhere << "\n";
    std::size_t width = 6;
    for (const auto& s : stats) width = std::max(width, s.name.size());
    auto pad = [](const std::string& s, std::size_t w) {
        return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
    };
    std::cout << pad("column", width) << ' ' << pad("mean", 13) << ' ' << pad("error", 13) << ' '
              << pad("samples", 8) << ' ' << pad("min", 13) << ' ' << pad("max", 13) << '\n';
    for (const auto& s : stats) {
        std::cout << pad(s.name, width) << ' ' << pad(brief(s.mean), 13) << ' '
                  << pad(brief(s.error), 13) << ' ' << pad(std::to_string(s.samples), 8) << ' '
                  << pad(brief(s.min), 13) << ' ' << pad(brief(s.max), 13) << '\n';
    }
    std::cout << appName << ": wrote " << output.string() << '\n';
}

}  // namespace

int main(int argc, char** argv) {
    return pendular::io::runGuarded(appName, [&] {
        const auto options = parse(argc, argv);
        if (options) run(*options);
        return 0;
    });
}
