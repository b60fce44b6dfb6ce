// plotSweep: one PNG of a column of a parameter-sweep table against another, a line per group.
//
// Reads the sweep table (postProcessing/sweep.csv of a regime-map case, or any CSV with one
// header line), keeps the rows whose status is done and that match every --where, and draws y
// (or the ratio of two columns) against x with gnuplot's pngcairo terminal: one line per
// distinct combination of the --group columns, with error bars from the column <y>Error when the
// table has it. The gnuplot script is written beside the PNG and run.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "io/Application.hpp"
#include "io/CommandLine.hpp"
#include "io/GnuplotScript.hpp"
#include "io/InputError.hpp"
#include "io/RowFilter.hpp"
#include "io/SeriesReader.hpp"
#include "io/SweepTablePath.hpp"

namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;
using pendular::io::GnuplotScript;
using pendular::io::InputError;
using pendular::io::SeriesReader;

constexpr const char* appName = "plotSweep";
struct Options {
    fs::path table;
    std::string x, y;  ///< y: the column, or "A/B" with ratio
    std::optional<std::pair<std::string, std::string>> ratio;
    std::vector<std::string> group;
    pendular::io::RowFilter where;
    std::optional<fs::path> output;
    std::string title, gnuplot, xLabel, yLabel;
    bool logx = false, logy = false, lines = false, scriptOnly = false;
};

std::vector<std::string> splitList(const std::string& list, const std::string& what) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const auto comma = list.find(',', start);
        const auto item = list.substr(start, comma - start);
        if (item.empty()) throw InputError("empty column name in " + what + " '" + list + "'");
        if (std::find(items.begin(), items.end(), item) != items.end()) {
            throw InputError("column '" + item + "' is listed twice in " + what + " '" + list +
                             "'");
        }
        items.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return items;
}

std::string help(const po::options_description& options) {
    std::ostringstream s;
    s << "Usage: plotSweep [--case DIR | --table FILE] --x COLUMN (--y COLUMN | --ratio A/B)\n"
         "                 [--group a,b] [--where column=value]... [--logx] [--logy]\n"
         "                 [--lines] [--xlabel TEXT] [--ylabel TEXT] [--title TEXT]\n"
         "                 [--output FILE.png]\n\n"
         "Plots one column of a parameter-sweep table against another, one line per distinct\n"
         "combination of the --group columns, with error bars from the column <y>Error if the\n"
         "table has it (for --ratio A/B, propagated from AError and BError when both exist);\n"
         "a point whose error is nan gets an open symbol and no bar, with a warning naming\n"
         "its rows.\n"
         "Only rows whose status is done are used (all rows if the table has no status\n"
         "column). Rows with a non-finite x or y are left out, and so are values <= 0 on a\n"
         "logarithmic axis, each with a note. Points are sorted by x within a line. It\n"
         "writes a gnuplot script beside the PNG (rerun or edit it with `gnuplot SCRIPT`)\n"
         "and runs it. Any CSV table with one header line can be plotted, e.g. a time\n"
         "series per run with --group run --lines.\n"
      << options
      << "\nExit status: 0 on success; 2 for bad input (unknown option or column, a malformed\n"
         "--where or --ratio, no row to plot); 1 if gnuplot is missing or fails.\n"
         "\nExamples:\n"
         "  plotSweep --case . --x phi --y qcondStar --group model,Gamma --where gammaStar=1e-4 "
         "--logy\n"
         "  plotSweep --table sweep.csv --x phi --ratio Zb/Zc --group epsilon --where model=C\n"
         "  plotSweep --table curves.csv --x timeOverContactTime --y bridgeVolumeStar --group run "
         "--lines --xlabel t/t_c\n";
    return s.str();
}

std::optional<Options> parse(int argc, char** argv) {
    po::options_description desc("Options", 100, 50);
    // clang-format off
    desc.add_options()
        ("x", po::value<std::string>()->value_name("COLUMN"), "column on the x axis (required)")
        ("y", po::value<std::string>()->value_name("COLUMN"), "column on the y axis")
        ("ratio", po::value<std::string>()->value_name("A/B"),
         "plot column A divided by column B instead of --y")
        ("group", po::value<std::string>()->value_name("a,b,..."),
         "one line per distinct combination of these columns (default: one line); numbers "
         "equal to a relative 1e-9 are the same")
        ("where", po::value<std::vector<std::string>>()->composing()->value_name("column=value"),
         "keep only rows whose column equals value (repeatable; all must hold): numbers "
         "compared to a relative 1e-9, text exactly")
        ("logx", po::bool_switch(), "logarithmic x axis")
        ("logy", po::bool_switch(), "logarithmic y axis")
        ("lines", po::bool_switch(), "plain lines, no points or error bars (dense curves, e.g. "
         "a time series per group)")
        ("xlabel", po::value<std::string>()->value_name("TEXT"),
         "x-axis label (default: the --x column)")
        ("ylabel", po::value<std::string>()->value_name("TEXT"),
         "y-axis label (default: the --y column, or A/B)")
        ("title", po::value<std::string>()->value_name("TEXT"), "plot title (default: none)")
        ("output", po::value<std::string>()->value_name("FILE.png"),
         "the PNG (default: beside the table, <table>_<y>_vs_<x>.png); the script goes beside "
         "it as .gp");
    // clang-format on
    desc.add(pendular::io::SweepTablePath::options()).add(GnuplotScript::options());
    po::variables_map vm;
    if (!pendular::io::CommandLine::storeTool(argc, argv, appName, desc, help, vm, std::cout)) {
        return std::nullopt;
    }

    Options o;
    o.table = pendular::io::SweepTablePath::table(vm);
    if (vm.count("x") == 0) throw InputError("--x COLUMN is required (see plotSweep --help)");
    o.x = vm["x"].as<std::string>();
    if ((vm.count("y") != 0) == (vm.count("ratio") != 0)) {
        throw InputError("give one of --y COLUMN and --ratio A/B (see plotSweep --help)");
    }
    if (vm.count("y") != 0) {
        o.y = vm["y"].as<std::string>();
    } else {
        o.y = vm["ratio"].as<std::string>();
        const auto slash = o.y.find('/');
        if (slash == std::string::npos || slash == 0 || slash + 1 == o.y.size() ||
            o.y.find('/', slash + 1) != std::string::npos) {
            throw InputError("--ratio '" + o.y + "' is not of the form A/B (two column names)");
        }
        o.ratio = std::make_pair(o.y.substr(0, slash), o.y.substr(slash + 1));
    }
    if (vm.count("group") != 0) o.group = splitList(vm["group"].as<std::string>(), "--group");
    if (vm.count("where") != 0)
        o.where = pendular::io::RowFilter(vm["where"].as<std::vector<std::string>>());
    o.logx = vm["logx"].as<bool>();
    o.logy = vm["logy"].as<bool>();
    o.lines = vm["lines"].as<bool>();
    o.xLabel = vm.count("xlabel") != 0 ? vm["xlabel"].as<std::string>() : o.x;
    o.yLabel = vm.count("ylabel") != 0 ? vm["ylabel"].as<std::string>() : o.y;
    if (vm.count("title") != 0) o.title = vm["title"].as<std::string>();
    if (vm.count("output") != 0) {
        o.output = fs::path(vm["output"].as<std::string>());
        if (o.output->filename().empty()) {
            throw InputError("--output '" + o.output->string() + "' is not a file name");
        }
    }
    o.gnuplot = vm["gnuplot"].as<std::string>();
    o.scriptOnly = vm["script-only"].as<bool>();
    return o;
}

bool sameNumber(double a, double b) { return pendular::io::RowFilter::sameNumber(a, b); }

/// One value of a group column: a number where the cell is one, else its text.
struct GroupValue {
    std::string text;
    std::optional<double> number;
    bool operator==(const GroupValue& o) const {
        return number && o.number ? sameNumber(*number, *o.number) : text == o.text;
    }
    bool operator<(const GroupValue& o) const {
        if (number && o.number) return *number < *o.number && !sameNumber(*number, *o.number);
        if (number.has_value() != o.number.has_value()) return number.has_value();
        return text < o.text;
    }
};

struct Group {
    std::vector<GroupValue> key;
    GnuplotScript::Curve curve;
};

void run(const Options& o) {
    const SeriesReader table(o.table);
    // Every named column is checked before anything is read or written.
    const std::vector<std::string> yColumns =
        o.ratio ? std::vector<std::string>{o.ratio->first, o.ratio->second}
                : std::vector<std::string>{o.y};
    table.columnIndex(o.x);
    for (const auto& c : yColumns) table.columnIndex(c);
    for (const auto& c : o.group) table.columnIndex(c);
    o.where.checkColumns(table);
    bool withErrors = true;
    for (const auto& c : yColumns) withErrors = withErrors && table.hasColumn(c + "Error");
    const bool hasStatus = table.hasColumn("status");

    std::size_t notDone = 0, filtered = 0, nonFinite = 0, nonPositiveX = 0, nonPositiveY = 0;
    std::vector<std::size_t> unknownErrors;  // rows plotted whose error is not a finite number
    std::vector<Group> groups;
    for (std::size_t r = 0; r < table.rows(); ++r) {
        if (hasStatus && table.cell(r, "status") != "done") {
            ++notDone;
            continue;
        }
        if (!o.where.keeps(table, r)) {
            ++filtered;
            continue;
        }
        const double x = table.number(r, o.x);
        double y = table.number(r, yColumns[0]);
        double error = withErrors ? table.number(r, yColumns[0] + "Error") : 0.0;
        if (o.ratio) {
            const double a = y, b = table.number(r, yColumns[1]);
            y = a / b;
            if (withErrors) {
                const double eb = table.number(r, yColumns[1] + "Error");
                error = std::abs(y) * std::hypot(error / a, eb / b);
            }
        }
        if (!std::isfinite(x) || !std::isfinite(y)) {
            ++nonFinite;
            continue;
        }
        if (o.logx && x <= 0.0) {
            ++nonPositiveX;
            continue;
        }
        if (o.logy && y <= 0.0) {
            ++nonPositiveY;
            continue;
        }
        std::vector<GroupValue> key;
        for (const auto& c : o.group) {
            const auto& cell = table.cell(r, c);
            key.push_back({cell, SeriesReader::parseNumber(cell)});
        }
        auto g = std::find_if(groups.begin(), groups.end(),
                              [&](const Group& gr) { return gr.key == key; });
        if (g == groups.end()) {
            std::string title;
            for (std::size_t k = 0; k < key.size(); ++k) {
                title += (k ? ", " : "") + o.group[k] + "=" + key[k].text;
            }
            const auto style =
                o.lines ? GnuplotScript::Style::lines : GnuplotScript::Style::automatic;
            groups.push_back({key, {title, {}, style, 0, 0}});
            g = groups.end() - 1;
        }
        if (withErrors && !std::isfinite(error)) unknownErrors.push_back(r + 1);
        g->curve.points.push_back({x, y, error});  // a non-finite error: drawn without a bar
    }

    const auto note = [](std::size_t count, const std::string& why) {
        if (count != 0) std::cerr << appName << ": note: " << count << " rows " << why << '\n';
    };
    if (!hasStatus) {
        std::cerr << appName << ": note: the table has no status column; every row is used\n";
    }
    note(notDone, "left out: status is not done");
    note(filtered, "left out by --where");
    note(nonFinite, "dropped: non-finite " + o.x + " or " + o.y);
    note(nonPositiveX, "dropped: " + o.x + " <= 0 on the logarithmic x axis");
    note(nonPositiveY, "dropped: " + o.y + " <= 0 on the logarithmic y axis");
    if (!unknownErrors.empty()) {
        std::string rows;
        for (std::size_t k = 0; k < unknownErrors.size() && k < 10; ++k)
            rows += (k ? ", " : "") + std::to_string(unknownErrors[k]);
        if (unknownErrors.size() > 10) rows += ", ...";
        const std::string column =
            o.ratio ? o.ratio->first + "Error or " + o.ratio->second + "Error" : o.y + "Error";
        std::cerr << appName << ": warning: " << unknownErrors.size() << " rows plotted have no "
                  << "error: " << column << " is not a finite number (nan) in row"
                  << (unknownErrors.size() > 1 ? "s " : " ") << rows << " of " << o.table.string()
                  << " (1 = the first row after the header); "
                  << "they are drawn as open symbols without an error bar, not as exact values\n";
    }
    if (groups.empty())
        throw InputError("nothing to plot: no row of " + o.table.string() + " left");

    std::stable_sort(groups.begin(), groups.end(),
                     [](const Group& a, const Group& b) { return a.key < b.key; });
    std::vector<GnuplotScript::Curve> curves;
    std::size_t points = 0;
    for (auto& g : groups) {
        if (o.group.empty()) g.curve.title = o.y;
        points += g.curve.points.size();
        curves.push_back(std::move(g.curve));
    }

    std::string yName = o.y;
    std::replace(yName.begin(), yName.end(), '/', '_');
    const fs::path png =
        fs::absolute(o.output.value_or(fs::path(o.table).replace_extension().string() + "_" +
                                       yName + "_vs_" + o.x + ".png"))
            .lexically_normal();
    GnuplotScript script(appName, fs::absolute(o.table).lexically_normal().string());
    std::cout << appName << ": " << groups.size() << " lines, " << points << " points\n";
    script.plotCurves(png, {o.xLabel, o.yLabel, o.title, o.logx, o.logy}, std::move(curves));
    script.writeAndRun(fs::path(png).replace_extension(".gp"), o.gnuplot, o.scriptOnly, std::cout);
}

}  // namespace

int main(int argc, char** argv) {
    return pendular::io::runGuarded(appName, [&] {
        const auto options = parse(argc, argv);
        if (options) run(*options);
        return 0;
    });
}
