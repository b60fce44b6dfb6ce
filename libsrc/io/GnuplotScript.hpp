// A gnuplot script for PNG plots (pngcairo): built in memory, written beside the PNGs, then run.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace pendular::io {

/// The gnuplot script of a plotting utility (plotSeries, plotSweep, collapseFit). The script is
/// plain text a user can rerun or edit (`gnuplot SCRIPT`): a header naming the tool and the data
/// it was made from, the pngcairo terminal (900×600, no enhanced text so names with _ and ^
/// print as they are), then one block per PNG. Data go into the script as inline blocks
/// (`$dataN << EOD`), so the script does not depend on the table it came from. Numbers are
/// written in the shortest form that reads back exactly.
///
/// run() starts the gnuplot program without a shell (posix_spawnp, looked up on PATH). A program
/// that cannot be started, fails or writes no image is a std::runtime_error (exit status 1 of the
/// utilities) whose message says how to install gnuplot (Debian: gnuplot-nox) and where the
/// script is.
class GnuplotScript {
public:
    /// How a curve is drawn. automatic: error bars joined by lines if any point has a finite,
    /// positive error, else lines with points.
    enum class Style { automatic, lines, points, linesPoints, errorLines, errorBars };

    /// One point of a curve; a zero yError draws no bar. In a curve drawn with error bars, a
    /// non-finite yError (unknown) draws no bar either, but an open symbol with its own key entry
    /// ("error unknown, no bar"), so that the point does not look exact; the line runs through it.
    struct Point {
        double x = 0.0, y = 0.0, yError = 0.0;
    };

    /// One curve of a plot, drawn in the order given; its points are sorted by x (stable).
    struct Curve {
        std::string title;  ///< key entry; empty: none
        std::vector<Point> points;
        Style style = Style::automatic;
        int pointType = 0;  ///< gnuplot pointtype; 0: one chosen by the curve's position
        int lineType = 0;   ///< gnuplot linecolor index; 0: gnuplot's own sequence
    };

    /// Axis settings of one plot.
    struct Axes {
        std::string xLabel, yLabel, title;
        bool logx = false, logy = false;
        /// `set key ...` arguments; "off" for none.
        std::string key = "top left box opaque width 1";
    };

    /// Starts a script made by tool from source (a file name or a description).
    GnuplotScript(const std::string& tool, const std::string& source);

    /// A gnuplot single-quoted string literal (a quote inside is doubled).
    static std::string quoted(const std::string& text);
    /// The shortest text that reads back as exactly v (std::to_chars); nan, inf as gnuplot reads.
    static std::string number(double v);

    /// Appends text as it is.
    void add(const std::string& text) { text_ += text; }
    /// Appends an inline data block of rows of numbers and returns its name ($data1, ...).
    std::string addData(const std::vector<std::vector<double>>& rows,
                        const std::string& comment = "");
    /// Appends `set output 'png'` and remembers the PNG for run().
    void setOutput(const std::filesystem::path& png);
    /// One PNG of curves: resets the axis settings of an earlier plot, sets axes, writes each
    /// curve's data block and the plot command, `unset output`. At least one curve with points.
    void plotCurves(const std::filesystem::path& png, const Axes& axes, std::vector<Curve> curves);

    const std::string& text() const { return text_; }
    /// The PNGs named by setOutput and plotCurves, in order.
    const std::vector<std::filesystem::path>& outputs() const { return outputs_; }

    /// Writes the script to path (creating its folder); std::runtime_error if it cannot.
    void write(const std::filesystem::path& path) const;
    /// Removes the PNGs it will draw, runs `program path` and checks that every PNG was written.
    void run(const std::string& program, const std::filesystem::path& path) const;

    /// What a plotting tool does at the end: writes the script to path, says so on log
    /// ("<tool>: wrote <path>"), and unless scriptOnly runs program on it and names each PNG.
    void writeAndRun(const std::filesystem::path& path, const std::string& program, bool scriptOnly,
                     std::ostream& log) const;

    /// The command-line options of a plotting tool: --gnuplot PROGRAM (default gnuplot) and
    /// --script-only.
    static boost::program_options::options_description options();

private:
    std::string tool_;
    std::string text_;
    std::vector<std::filesystem::path> outputs_;
    int blocks_ = 0;
};

}  // namespace pendular::io
