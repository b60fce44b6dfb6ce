// A gnuplot script for PNG plots (pngcairo): built in memory, written beside the PNGs, then run.
#include "io/GnuplotScript.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/Version.hpp"
#include "io/NumberText.hpp"

extern char** environ;

namespace pendular::io {

namespace fs = std::filesystem;

namespace {

bool hasErrorBar(const GnuplotScript::Point& p) {
    return std::isfinite(p.yError) && p.yError > 0.0;
}

std::string withClause(GnuplotScript::Style style, bool anyErrors) {
    using Style = GnuplotScript::Style;
    if (style == Style::automatic) style = anyErrors ? Style::errorLines : Style::linesPoints;
    switch (style) {
        case Style::lines:
            return "using 1:2 with lines linewidth 2";
        case Style::points:
            return "using 1:2 with points";
        case Style::linesPoints:
            return "using 1:2 with linespoints linewidth 2";
        case Style::errorLines:
            return "using 1:2:3 with yerrorlines linewidth 2";
        case Style::errorBars:
            return "using 1:2:3 with yerrorbars";
        case Style::automatic:
            break;
    }
    return "using 1:2 with linespoints linewidth 2";
}

}  // namespace

GnuplotScript::GnuplotScript(const std::string& tool, const std::string& source) : tool_(tool) {
    text_ = "# Written by " + tool + " (pendular " + std::string(pendular::version) + ") from " +
            source +
            "\n# Run it again with: gnuplot <this file>\n"
            "set terminal pngcairo size 900,600 noenhanced font ',11'\n"
            "set grid\n";
}

std::string GnuplotScript::quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        out += c;
        if (c == '\'') out += '\'';
    }
    return out + "'";
}

std::string GnuplotScript::number(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
    return exactText(v);
}

std::string GnuplotScript::addData(const std::vector<std::vector<double>>& rows,
                                   const std::string& comment) {
    const std::string name = "$data" + std::to_string(++blocks_);
    text_ += "\n";
    if (!comment.empty()) text_ += "# " + comment + "\n";
    text_ += name + " << EOD\n";
    for (const auto& row : rows) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            if (c != 0) text_ += ' ';
            text_ += number(row[c]);
        }
        text_ += '\n';
    }
    text_ += "EOD\n";
    return name;
}

void GnuplotScript::setOutput(const fs::path& png) {
    text_ += "\nset output " + quoted(png.string()) + "\n";
    outputs_.push_back(png);
}

void GnuplotScript::plotCurves(const fs::path& png, const Axes& axes, std::vector<Curve> curves) {
    curves.erase(std::remove_if(curves.begin(), curves.end(),
                                [](const Curve& c) { return c.points.empty(); }),
                 curves.end());
    if (curves.empty()) throw std::invalid_argument("GnuplotScript::plotCurves: no points");
    if (!outputs_.empty()) {
        text_ +=
            "\nunset logscale\nunset title\nset offsets 0, 0, 0, 0\nset format x\nset format y\n";
    }
    text_ += "\nset key " + axes.key + "\nset xlabel " + quoted(axes.xLabel) + "\nset ylabel " +
             quoted(axes.yLabel) + "\n";
    if (!axes.title.empty()) text_ += "set title " + quoted(axes.title) + "\n";
    if (axes.logx) text_ += "set logscale x\n";
    if (axes.logy) text_ += "set logscale y\n";
    // Decades as 0.001 or 1e-06, not gnuplot's fixed 0.0010000 of a log axis.
    if (axes.logx) text_ += "set format x '%g'\n";
    if (axes.logy) text_ += "set format y '%g'\n";
    // A margin inside the axes, so that points on the edge of the range stay whole.
    text_ += "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n";
    // A curve drawn with error bars whose error is unknown (non-finite) at some points: those
    // points get no bar, as if exact, but an open symbol of their own in the key ("error
    // unknown"), and the curve's line still runs through them. Its pieces share one colour, so
    // the colours are then given explicitly (gnuplot's own sequence, 1, 2, ...).
    const auto resolved = [](const Curve& c) {
        const bool anyErrors = std::any_of(c.points.begin(), c.points.end(), hasErrorBar);
        return c.style == Style::automatic ? (anyErrors ? Style::errorLines : Style::linesPoints)
                                           : c.style;
    };
    const auto unknownError = [](const Point& p) { return !std::isfinite(p.yError); };
    const auto marksUnknown = [&](const Curve& c) {
        const Style style = resolved(c);
        return (style == Style::errorLines || style == Style::errorBars) &&
               std::any_of(c.points.begin(), c.points.end(), unknownError);
    };
    const bool explicitColours = std::any_of(curves.begin(), curves.end(), marksUnknown);
    const auto rowsOf = [](const std::vector<Point>& points) {
        std::vector<std::vector<double>> rows;
        rows.reserve(points.size());
        for (const auto& p : points) rows.push_back({p.x, p.y, hasErrorBar(p) ? p.yError : 0.0});
        return rows;
    };
    std::string plot = "plot ";
    const auto element = [&](const std::string& text) {
        if (plot != "plot ") plot += ", \\\n     ";
        plot += text;
    };
    for (std::size_t s = 0; s < curves.size(); ++s) {
        auto& c = curves[s];
        std::stable_sort(c.points.begin(), c.points.end(),
                         [](const Point& a, const Point& b) { return a.x < b.x; });
        const Style style = resolved(c);
        const int type = c.pointType ? c.pointType : 5 + 2 * static_cast<int>(s % 4);
        const int colour = c.lineType ? c.lineType : explicitColours ? static_cast<int>(s) + 1 : 0;
        const std::string colourText = colour ? " linecolor " + std::to_string(colour) : "";
        const std::string title = c.title.empty() ? " notitle" : " title " + quoted(c.title);
        const std::string comment = c.title.empty() ? "" : "curve " + c.title;
        if (!marksUnknown(c)) {
            std::string e = addData(rowsOf(c.points), comment) + " " + withClause(style, true);
            if (style != Style::lines) e += " pointtype " + std::to_string(type);
            element(e + colourText + title);
            continue;
        }
        std::vector<Point> known, unknown;
        for (const auto& p : c.points) (unknownError(p) ? unknown : known).push_back(p);
        if (style == Style::errorLines) {
            element(addData(rowsOf(c.points), comment + " (all points: the line)") +
                    " using 1:2 with lines linewidth 2" + colourText + " notitle");
        }
        if (!known.empty()) {
            element(addData(rowsOf(known), comment + " (known errors)") + " " +
                    withClause(style, true) + " pointtype " + std::to_string(type) + colourText +
                    title);
        }
        // The open symbol of a filled one (gnuplot 5, 7, 9, 11 are filled 4, 6, 8, 10).
        const int open = type >= 5 && type % 2 == 1 ? type - 1 : 6;
        element(addData(rowsOf(unknown), comment + " (error unknown)") +
                " using 1:2 with points pointsize 1.5 pointtype " + std::to_string(open) +
                colourText + " title " +
                quoted((c.title.empty() ? "" : c.title + ": ") + "error unknown, no bar"));
    }
    setOutput(png);
    text_ += plot + "\nunset output\n";
}

void GnuplotScript::write(const fs::path& path) const {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::out | std::ios::trunc);
    out << text_;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

void GnuplotScript::run(const std::string& program, const fs::path& path) const {
    for (const auto& png : outputs_) fs::remove(png);
    std::vector<std::string> args = {program, path.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
    if (rc != 0) {
        throw std::runtime_error(
            "cannot run '" + program + "' (" + std::strerror(rc) +
            "): gnuplot is needed for the plots (Debian: apt-get install gnuplot-nox); the "
            "script is in " +
            path.string());
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) throw std::runtime_error("waiting for gnuplot failed");
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string how = WIFEXITED(status)
                                    ? "exit status " + std::to_string(WEXITSTATUS(status))
                                    : "killed by a signal";
        throw std::runtime_error("'" + program + " " + path.string() + "' failed (" + how + ")");
    }
    for (const auto& png : outputs_) {
        std::error_code ec;
        if (!fs::exists(png, ec) || fs::file_size(png, ec) == 0) {
            throw std::runtime_error("gnuplot wrote no image to " + png.string());
        }
    }
}

void GnuplotScript::writeAndRun(const fs::path& path, const std::string& program, bool scriptOnly,
                                std::ostream& log) const {
    write(path);
    log << tool_ << ": wrote " << path.string() << '\n';
    if (scriptOnly) return;
    run(program, path);
    for (const auto& png : outputs_) log << tool_ << ": wrote " << png.string() << '\n';
}

boost::program_options::options_description GnuplotScript::options() {
    namespace po = boost::program_options;
    po::options_description o("Plotting", 100, 50);
    // clang-format off
    o.add_options()
        ("gnuplot", po::value<std::string>()->default_value("gnuplot")->value_name("PROGRAM"),
         "gnuplot program to run (looked up on PATH)")
        ("script-only", po::bool_switch(), "write the gnuplot script but do not run gnuplot");
    // clang-format on
    return o;
}

}  // namespace pendular::io
