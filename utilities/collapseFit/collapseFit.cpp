// collapseFit: fits the regime-map collapse (φ_c, a, b, s, k) and the Γ power laws to a sweep.
//
// Reads a sweep table (postProcessing/sweep.csv of a regime-map case), keeps the finished and
// converged runs, fits q*/|φ_p − φ_c|^a = k(G) (γ*/|φ_p − φ_c|^b)^s on the inertial and the
// quasi-static branch with analysis::CollapseFit (Ceres Solver), fits k_inert and the
// quasi-static flux against the group column G (Γ or Pe) with analysis::PowerLawFit, prints the
// results, writes them to <output>/collapseFit.json and plots the raw map, the collapse and the
// power laws with gnuplot.
#include "analysis/CollapseFit.hpp"

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/PowerLawFit.hpp"
#include "core/Version.hpp"
#include "io/Application.hpp"
#include "io/AtomicFile.hpp"
#include "io/CommandLine.hpp"
#include "io/GnuplotScript.hpp"
#include "io/InputError.hpp"
#include "io/RowFilter.hpp"
#include "io/SeriesReader.hpp"
#include "io/SweepTablePath.hpp"

namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;
using nlohmann::json;
using pendular::analysis::CollapseFit;
using pendular::analysis::PowerLawFit;
using pendular::io::GnuplotScript;
using pendular::io::InputError;
using pendular::io::RowFilter;
using pendular::io::SeriesReader;

constexpr const char* appName = "collapseFit";

struct Options {
    fs::path table, output;
    std::string flux = "qcondStar";
    std::optional<std::string> group = "Gamma";  ///< nullopt: --group none
    CollapseFit::Settings fit;
    bool includeUnconverged = false;
    RowFilter where;
    std::optional<double> qsPhi, qsGammaStar;
    bool plots = true, scriptOnly = false;
    std::string gnuplot;
};

std::string brief(double v, int digits = 6) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

bool same(double u, double v) { return RowFilter::sameNumber(u, v); }

std::string help(const po::options_description& options) {
    std::ostringstream s;
    s << "Usage: collapseFit [--case DIR | --table FILE] [--flux COLUMN] [--group COLUMN|none]\n"
         "                   [--fix name=value,...] [--bootstrap N] [--include-unconverged]\n"
         "                   [--where column=value]...\n"
         "                   [--qs-phi PHI] [--qs-gammastar GAMMASTAR] [--output DIR] "
         "[--no-plots]\n\n"
         "Fits the collapse of a regime map: with x = gammaStar/|phi - phic|^b and\n"
         "y = q*/|phi - phic|^a, y = k_inert(G) x^sInertial for phi < phic and\n"
         "y = k_qs(G) x^sQuasiStatic for phi > phic, G the --group column (Gamma, Pe). The fit\n"
         "is in log10 q*, weighted by the error column <flux>Error (sigma of log10 q* floored\n"
         "at --sigma-floor decades), with phic profiled between neighbouring phi values, by\n"
         "Ceres Solver. Uncertainties: the covariance at the best fit (scaled by\n"
         "max(1, chi2/dof)) and a bootstrap over the points; both are reported. It also fits\n"
         "k_inert and the quasi-static q* (at the largest phi and smallest gammaStar, or\n"
         "--qs-phi, --qs-gammastar) against G as power laws.\n\n"
         "Rows used: status done; steadyState maxStrain only with --include-unconverged;\n"
         "q* <= 0 cannot be fitted in log space and is skipped. Every row left out is counted,\n"
         "with the reason. Results: <output>/collapseFit.json; plots (gnuplot, pngcairo):\n"
         "collapseFit_raw*.png, collapseFit_collapse.png, collapseFit_kInertial.png,\n"
         "collapseFit_quasiStatic.png and the script collapseFit.gp.\n"
      << options
      << "\nExit status: 0 on success; 2 for bad input (unknown option, missing column or\n"
         "file, unknown --fix name, no usable rows); 1 if the fit fails or gnuplot is missing.\n"
         "\nExamples:\n"
         "  collapseFit --case .\n"
         "  collapseFit --table sweep.csv --fix phic=0.59,a=0.1667,b=1.8 --bootstrap 200\n"
         "  collapseFit --case heatMap --group none\n";
    return s.str();
}

double parseNumber(const std::string& text, const std::string& what) {
    const auto v = SeriesReader::parseNumber(text);
    if (!v || !std::isfinite(*v)) {
        throw InputError(what + ": '" + text + "' is not a finite number");
    }
    return *v;
}

std::optional<Options> parse(int argc, char** argv) {
    po::options_description desc("Options", 100, 50);
    // clang-format off
    desc.add_options()
        ("flux", po::value<std::string>()->default_value("qcondStar")->value_name("COLUMN"),
         "the flux column; its error column is <COLUMN>Error")
        ("group", po::value<std::string>()->default_value("Gamma")->value_name("COLUMN"),
         "the column k depends on (Gamma; Pe for heat), or none for a single k")
        ("fix", po::value<std::vector<std::string>>()->composing()->value_name("name=value,..."),
         "hold parameters fixed: any of phic, a, b, sInertial, sQuasiStatic (repeatable)")
        ("bootstrap", po::value<long>()->default_value(100)->value_name("N"),
         "bootstrap replicates for the errors (0: covariance errors only)")
        ("seed", po::value<long>()->default_value(1)->value_name("S"), "bootstrap seed")
        ("sigma-floor", po::value<double>()->default_value(0.01)->value_name("DECADES"),
         "smallest error of log10 q* a point is given")
        ("where", po::value<std::vector<std::string>>()->composing()->value_name("column=value"),
         "use only the rows where the column has this value (repeatable; numbers compare to 1e-9)")
        ("include-unconverged", po::bool_switch(),
         "also use runs that stopped at the maximum strain (steadyState maxStrain)")
        ("qs-phi", po::value<double>()->value_name("PHI"),
         "phi of the quasi-static flux law (default: the largest phi used)")
        ("qs-gammastar", po::value<double>()->value_name("GAMMASTAR"),
         "gammaStar of the quasi-static flux law (default: the smallest gammaStar used)")
        ("output", po::value<std::string>()->value_name("DIR"),
         "where collapseFit.json and the plots go (default: DIR/postProcessing of --case, or "
         "the folder of --table)")
        ("plots", po::bool_switch(), "draw the plots (the default)")
        ("no-plots", po::bool_switch(), "do not draw plots");
    // clang-format on
    desc.add(pendular::io::SweepTablePath::options()).add(GnuplotScript::options());
    po::variables_map vm;
    if (!pendular::io::CommandLine::storeTool(argc, argv, appName, desc, help, vm, std::cout)) {
        return std::nullopt;
    }

    Options o;
    o.table = pendular::io::SweepTablePath::table(vm);
    o.output = pendular::io::SweepTablePath::outputFolder(vm);
    if (vm.count("output") != 0) o.output = vm["output"].as<std::string>();
    o.flux = vm["flux"].as<std::string>();
    const auto group = vm["group"].as<std::string>();
    o.group = group == "none" ? std::nullopt : std::optional<std::string>(group);
    if (vm.count("fix") != 0) {
        for (const auto& list : vm["fix"].as<std::vector<std::string>>()) {
            std::size_t start = 0;
            while (true) {
                const auto comma = list.find(',', start);
                const auto item = list.substr(start, comma - start);
                const auto eq = item.find('=');
                if (eq == std::string::npos || eq == 0) {
                    throw InputError("--fix '" + item + "' is not of the form name=value (names: " +
                                     "phic, a, b, sInertial, sQuasiStatic)");
                }
                const auto name = item.substr(0, eq);
                const double value = parseNumber(item.substr(eq + 1), "--fix " + name);
                try {
                    o.fit.fix(name, value);
                } catch (const std::invalid_argument& e) {
                    throw InputError(std::string("--fix: ") + e.what());
                }
                if (comma == std::string::npos) break;
                start = comma + 1;
            }
        }
    }
    const long bootstrap = vm["bootstrap"].as<long>();
    if (bootstrap < 0 || bootstrap > 100000) {
        throw InputError("--bootstrap " + std::to_string(bootstrap) +
                         " is out of range (0 to 100000)");
    }
    o.fit.bootstrap = static_cast<std::size_t>(bootstrap);
    const long seed = vm["seed"].as<long>();
    if (seed < 0) throw InputError("--seed " + std::to_string(seed) + " must be >= 0");
    o.fit.seed = static_cast<std::uint64_t>(seed);
    o.fit.sigmaFloor = vm["sigma-floor"].as<double>();
    if (!(o.fit.sigmaFloor > 0.0) || !std::isfinite(o.fit.sigmaFloor)) {
        throw InputError("--sigma-floor " + brief(o.fit.sigmaFloor) + " must be > 0");
    }
    o.includeUnconverged = vm["include-unconverged"].as<bool>();
    if (vm.count("where") != 0) o.where = RowFilter(vm["where"].as<std::vector<std::string>>());
    if (vm.count("qs-phi") != 0) o.qsPhi = vm["qs-phi"].as<double>();
    if (vm.count("qs-gammastar") != 0) o.qsGammaStar = vm["qs-gammastar"].as<double>();
    if (vm["plots"].as<bool>() && vm["no-plots"].as<bool>()) {
        throw InputError("give --plots or --no-plots, not both");
    }
    o.plots = !vm["no-plots"].as<bool>();
    o.gnuplot = vm["gnuplot"].as<std::string>();
    o.scriptOnly = vm["script-only"].as<bool>();
    return o;
}

/// The rows of the table the fit uses, as CollapseFit points, and what was left out.
struct Selection {
    std::vector<CollapseFit::Point> points;
    std::vector<std::size_t> rows;                             ///< table row of each point
    std::map<std::string, std::vector<std::size_t>> excluded;  ///< reason → file lines
    std::size_t total = 0;
};

Selection select(const SeriesReader& table, const Options& o) {
    const std::string error = o.flux + "Error";
    std::vector<std::string> required = {"status", "phi", "gammaStar", o.flux, error};
    if (o.group) required.push_back(*o.group);
    for (const auto& c : required) {
        if (!table.hasColumn(c)) {
            std::string columns;
            for (const auto& n : table.columnNames()) columns += (columns.empty() ? "" : ", ") + n;
            std::string hint;
            if (o.group && c == *o.group) hint = " (heat tables: --group Pe or --group none)";
            if (c == error) hint = " (the error column of --flux " + o.flux + ")";
            throw InputError("sweep table " + table.path().string() + " has no column '" + c + "'" +
                             hint + "; its columns: " + columns);
        }
    }
    o.where.checkColumns(table);
    const bool hasSteady = table.hasColumn("steadyState");
    Selection s;
    s.total = table.rows();
    for (std::size_t r = 0; r < table.rows(); ++r) {
        const auto& status = table.cell(r, "status");
        if (status != "done") {
            s.excluded["status " + (status.empty() ? std::string("empty") : status)].push_back(
                table.lineNumber(r));
            continue;
        }
        if (!o.where.keeps(table, r)) {
            s.excluded["left out by --where"].push_back(table.lineNumber(r));
            continue;
        }
        if (hasSteady && table.cell(r, "steadyState") == "maxStrain" && !o.includeUnconverged) {
            s.excluded["steadyState maxStrain (not converged; --include-unconverged uses them)"]
                .push_back(table.lineNumber(r));
            continue;
        }
        CollapseFit::Point p;
        p.phi = table.number(r, "phi");
        p.gammaStar = table.number(r, "gammaStar");
        p.group = o.group ? table.number(r, *o.group) : 0.0;
        p.flux = table.number(r, o.flux);
        p.fluxError = table.number(r, error);
        s.points.push_back(p);
        s.rows.push_back(r);
    }
    return s;
}

json estimateJson(const CollapseFit::Estimate& e) {
    return {{"value", e.value},
            {"fixed", e.fixed},
            {"covarianceError", e.covarianceError},
            {"bootstrapError", e.bootstrapError},
            {"bootstrapSamples", e.bootstrapSamples}};
}

json lawJson(const PowerLawFit::Result& r) {
    return {{"exponent", r.exponent},
            {"exponentError", r.exponentError},
            {"log10Prefactor", r.log10Prefactor},
            {"log10PrefactorError", r.log10PrefactorError},
            {"points", r.points},
            {"chi2", r.chi2},
            {"dof", r.dof},
            {"scatterDecades", r.scatterDecades}};
}

/// The quasi-static flux at one φ_p and γ* against the group.
struct QuasiStaticLaw {
    double phi = 0.0, gammaStar = 0.0;
    std::vector<double> group, flux, error;
    std::optional<PowerLawFit::Result> fit;
    std::string note;
};

QuasiStaticLaw quasiStaticLaw(const Selection& s, const Options& o) {
    QuasiStaticLaw law;
    if (!o.group) {
        law.note = "no group column (--group none): no power law in the group";
        return law;
    }
    std::vector<const CollapseFit::Point*> usable;
    for (const auto& p : s.points) {
        if (p.flux > 0.0 && std::isfinite(p.flux) && p.gammaStar > 0.0) usable.push_back(&p);
    }
    if (usable.empty()) return law;
    law.phi = o.qsPhi.value_or(-INFINITY);
    law.gammaStar = o.qsGammaStar.value_or(INFINITY);
    if (!o.qsPhi) {
        for (const auto* p : usable) law.phi = std::max(law.phi, p->phi);
    }
    if (!o.qsGammaStar) {
        for (const auto* p : usable) {
            if (same(p->phi, law.phi)) law.gammaStar = std::min(law.gammaStar, p->gammaStar);
        }
    }
    for (const auto* p : usable) {
        if (same(p->phi, law.phi) && same(p->gammaStar, law.gammaStar) && p->group > 0.0) {
            law.group.push_back(p->group);
            law.flux.push_back(p->flux);
            law.error.push_back(p->fluxError);
        }
    }
    if (law.group.empty() && (o.qsPhi || o.qsGammaStar)) {
        throw InputError("no used row has phi = " + brief(law.phi) + " and gammaStar = " +
                         brief(law.gammaStar) + " (--qs-phi, --qs-gammastar)");
    }
    try {
        law.fit = PowerLawFit::fit(law.group, law.flux, law.error, o.fit.sigmaFloor);
    } catch (const std::invalid_argument&) {
        law.note = "fewer than two distinct " + *o.group +
                   " values with q* > 0 at phi = " + brief(law.phi) +
                   ", gammaStar = " + brief(law.gammaStar);
    }
    return law;
}

std::string groupLabel(const Options& o, double value) {
    return o.group ? *o.group + "=" + GnuplotScript::number(value) : std::string("all");
}

/// Filled symbols for the inertial branch, open ones for the quasi-static, one shape per group.
int pointType(int branch, std::size_t group) {
    static const int filled[] = {7, 5, 9, 11, 13, 15}, open[] = {6, 4, 8, 10, 12, 14};
    return (branch == 0 ? filled : open)[group % 6];
}

/// A master line k x^s over [lo, hi], log-spaced.
GnuplotScript::Curve masterLine(const std::string& title, double logk, double s, double lo,
                                double hi, int color) {
    GnuplotScript::Curve c{title, {}, GnuplotScript::Style::lines, 0, color};
    for (int i = 0; i <= 40; ++i) {
        const double x = lo * std::pow(hi / lo, i / 40.0);
        c.points.push_back({x, std::pow(10.0, logk) * std::pow(x, s), 0.0});
    }
    return c;
}

GnuplotScript::Curve lawLine(const PowerLawFit::Result& law, const std::vector<double>& x) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    return masterLine(
        "fit: exponent " + brief(law.exponent, 4) + " ± " + brief(law.exponentError, 2),
        law.log10Prefactor, law.exponent, *lo, *hi, 0);
}

void plot(const Options& o, const SeriesReader& table, const Selection& sel,
          const CollapseFit::Result& r, const QuasiStaticLaw& qs) {
    const fs::path dir = fs::absolute(o.output).lexically_normal();
    GnuplotScript script(appName, fs::absolute(table.path()).lexically_normal().string());
    const auto& par = r.parameters;
    // (a) the raw map: q* against γ*, a line per φ_p, a PNG per group.
    for (std::size_t g = 0; g < r.groups.size(); ++g) {
        std::vector<GnuplotScript::Curve> curves;
        std::vector<double> phis;
        for (const auto& f : r.points) {
            if (f.group != g) continue;
            const auto& p = sel.points[f.index];
            auto it =
                std::find_if(phis.begin(), phis.end(), [&](double v) { return same(v, p.phi); });
            if (it == phis.end()) {
                phis.push_back(p.phi);
                curves.push_back({"phi=" + GnuplotScript::number(p.phi),
                                  {},
                                  GnuplotScript::Style::automatic,
                                  0,
                                  0});
                it = phis.end() - 1;
            }
            curves[static_cast<std::size_t>(it - phis.begin())].points.push_back(
                {p.gammaStar, p.flux, p.fluxError});
        }
        std::vector<std::size_t> order(curves.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::sort(order.begin(), order.end(), [&](auto u, auto v) { return phis[u] < phis[v]; });
        std::vector<GnuplotScript::Curve> sorted;
        for (auto k : order) sorted.push_back(curves[k]);
        const std::string name = o.group ? "collapseFit_raw_" + groupLabel(o, r.groups[g]) + ".png"
                                         : "collapseFit_raw.png";
        script.plotCurves(dir / name,
                          {"gammaStar", o.flux,
                           o.flux + " against gammaStar" +
                               (o.group ? ", " + groupLabel(o, r.groups[g]) : std::string()),
                           true, true},
                          std::move(sorted));
    }
    // (b) the collapse: y (over k of the group, with several groups) against x, two master lines.
    const bool normalise = r.groups.size() > 1;
    std::vector<GnuplotScript::Curve> curves;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {0.0, 0.0};
    for (int br = 0; br < 2; ++br) {
        const auto& ks = br == 0 ? r.kInertial : r.kQuasiStatic;
        for (std::size_t g = 0; g < r.groups.size(); ++g) {
            GnuplotScript::Curve c{std::string(br == 0 ? "inertial" : "quasi-static") +
                                       (o.group ? ", " + groupLabel(o, r.groups[g]) : ""),
                                   {},
                                   GnuplotScript::Style::errorBars,
                                   pointType(br, g),
                                   br == 0 ? 1 : 2};
            const double k = normalise ? std::pow(10.0, ks[g].log10k.value) : 1.0;
            for (const auto& f : r.points) {
                if (f.group != g || f.inertial != (br == 0)) continue;
                const auto& p = sel.points[f.index];
                c.points.push_back({f.x, f.y / k, p.fluxError / p.flux * f.y / k});
                lo[br] = std::min(lo[br], f.x);
                hi[br] = std::max(hi[br], f.x);
            }
            curves.push_back(std::move(c));
        }
    }
    for (int br = 0; br < 2; ++br) {
        if (!(hi[br] > 0.0)) continue;
        const double s = par[br == 0 ? CollapseFit::sInertial : CollapseFit::sQuasiStatic].value;
        const double logk =
            normalise ? 0.0 : (br == 0 ? r.kInertial : r.kQuasiStatic)[0].log10k.value;
        curves.push_back(masterLine(
            std::string(br == 0 ? "inertial" : "quasi-static") + " master line, s = " + brief(s, 4),
            logk, s, lo[br], hi[br], br == 0 ? 1 : 2));
    }
    script.plotCurves(dir / "collapseFit_collapse.png",
                      {"x = gammaStar / |phi - phic|^b",
                       normalise ? "y / k(" + *o.group + "),  y = " + o.flux + " / |phi - phic|^a"
                                 : "y = " + o.flux + " / |phi - phic|^a",
                       "collapse: phic = " + brief(par[CollapseFit::phic].value, 4) +
                           ", a = " + brief(par[CollapseFit::a].value, 3) +
                           ", b = " + brief(par[CollapseFit::b].value, 3),
                       true, true},
                      std::move(curves));
    // (c) the power laws in the group.
    if (r.kInertialLaw) {
        GnuplotScript::Curve k{"k_inert", {}, GnuplotScript::Style::errorBars, 7, 1};
        std::vector<double> x;
        for (const auto& c : r.kInertial) {
            if (!std::isfinite(c.log10k.value) || !(c.group > 0.0)) continue;
            const double v = std::pow(10.0, c.log10k.value);
            const double e = std::isfinite(c.log10k.covarianceError) ? c.log10k.covarianceError
                                                                     : c.log10k.bootstrapError;
            k.points.push_back({c.group, v, v * std::log(10.0) * e});
            x.push_back(c.group);
        }
        script.plotCurves(dir / "collapseFit_kInertial.png",
                          {*o.group, "k_inert", "k_inert against " + *o.group, true, true},
                          {k, lawLine(*r.kInertialLaw, x)});
    }
    if (qs.fit) {
        GnuplotScript::Curve q{o.flux, {}, GnuplotScript::Style::errorBars, 7, 2};
        for (std::size_t i = 0; i < qs.group.size(); ++i) {
            q.points.push_back({qs.group[i], qs.flux[i], qs.error[i]});
        }
        script.plotCurves(dir / "collapseFit_quasiStatic.png",
                          {*o.group, o.flux,
                           "quasi-static " + o.flux + " at phi = " + brief(qs.phi) +
                               ", gammaStar = " + brief(qs.gammaStar),
                           true, true},
                          {q, lawLine(*qs.fit, qs.group)});
    }
    script.writeAndRun(dir / "collapseFit.gp", o.gnuplot, o.scriptOnly, std::cout);
}

void run(const Options& o) {
    const SeriesReader table(o.table);
    const auto sel = select(table, o);
    CollapseFit::Result r;
    try {
        r = CollapseFit(sel.points, o.fit).fit();
    } catch (const std::invalid_argument& e) {
        std::string why = e.what();
        if (why.rfind("CollapseFit: ", 0) == 0) why = why.substr(13);
        throw InputError("no usable rows in " + table.path().string() + " to fit (" +
                         std::to_string(sel.points.size()) + " of " + std::to_string(sel.total) +
                         " rows selected): " + why);
    }
    const auto qs = quasiStaticLaw(sel, o);

    // Everything left out, with the reason.
    auto excluded = sel.excluded;
    json skippedRows = json::array();
    for (const auto& s : r.skipped) {
        excluded[s.reason].push_back(table.lineNumber(sel.rows[s.index]));
        skippedRows.push_back(
            {{"line", table.lineNumber(sel.rows[s.index])}, {"reason", s.reason}});
    }
    std::cout << appName << ": " << r.points.size() << " of " << sel.total << " rows of "
              << table.path().string() << " used\n";
    for (const auto& [why, lines] : excluded) {
        std::cout << "  left out: " << lines.size() << " rows: " << why << '\n';
    }
    for (const auto& s : r.skipped) {
        std::cout << "    line " << table.lineNumber(sel.rows[s.index]) << ": " << s.reason << '\n';
    }
    const auto& par = r.parameters;
    std::cout << "collapse of " << o.flux << ": y = " << o.flux
              << "/|phi - phic|^a = k x^s, x = gammaStar/|phi - phic|^b, k by "
              << (o.group ? *o.group : std::string("none (one k per branch)")) << '\n'
              << "  errors: covariance at the best fit (scaled by max(1, chi2/dof)) and bootstrap ("
              << r.bootstrapSucceeded << " of " << r.bootstrapRequested << " replicates)\n";
    auto line = [](const std::string& name, const std::string& value, const std::string& cov,
                   const std::string& boot) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "  %-28s %12s %12s %12s\n", name.c_str(), value.c_str(),
                      cov.c_str(), boot.c_str());
        std::cout << buf;
    };
    auto row = [&](const std::string& name, const CollapseFit::Estimate& e) {
        line(name, brief(e.value), e.fixed ? "fixed" : brief(e.covarianceError, 3),
             e.fixed ? "" : brief(e.bootstrapError, 3));
    };
    line("parameter", "value", "covariance", "bootstrap");
    for (std::size_t k = 0; k < CollapseFit::parameterCount; ++k) {
        row(CollapseFit::parameterNames()[k], par[k]);
    }
    for (int br = 0; br < 2; ++br) {
        for (const auto& c : br == 0 ? r.kInertial : r.kQuasiStatic) {
            row(std::string("log10 ") + (br == 0 ? "k_inert" : "k_qs") + "(" +
                    groupLabel(o, c.group) + ")",
                c.log10k);
        }
    }
    std::cout << "  scatter about the master curves [decades]: inertial "
              << brief(r.scatterInertial, 3) << " (" << r.inertialPoints
              << " points), quasi-static " << brief(r.scatterQuasiStatic, 3) << " ("
              << r.quasiStaticPoints << "), overall " << brief(r.scatterOverall, 3) << '\n'
              << "  chi2 = " << brief(r.chi2, 4) << " for " << r.dof << " degrees of freedom\n";
    if (!r.covarianceNote.empty()) std::cout << "  note: " << r.covarianceNote << '\n';
    for (const auto& n : r.notes) std::cout << "  note: " << n << '\n';
    if (r.kInertialLaw) {
        std::cout << "power law: k_inert ~ " << *o.group
                  << "^p, p = " << brief(r.kInertialLaw->exponent, 4) << " ± "
                  << brief(r.kInertialLaw->exponentError, 2) << " (weighted by the k errors) ± "
                  << brief(r.kInertialLawBootstrapError, 2) << " (bootstrap)\n";
    }
    if (qs.fit) {
        std::cout << "power law: quasi-static " << o.flux << " at phi = " << brief(qs.phi)
                  << ", gammaStar = " << brief(qs.gammaStar) << " ~ " << *o.group
                  << "^p, p = " << brief(qs.fit->exponent, 4) << " ± "
                  << brief(qs.fit->exponentError, 2) << " (" << qs.fit->points << " points)\n";
    } else if (!qs.note.empty()) {
        std::cout << "power law: quasi-static flux: " << qs.note << '\n';
    }

    json doc;
    doc["tool"] = appName;
    doc["version"] = pendular::version;
    doc["table"] = fs::absolute(table.path()).lexically_normal().string();
    doc["flux"] = o.flux;
    doc["group"] = o.group ? json(*o.group) : json(nullptr);
    doc["settings"] = {{"sigmaFloorDecades", o.fit.sigmaFloor},
                       {"gridPerInterval", o.fit.gridPerInterval},
                       {"phicMargin", o.fit.phicMargin},
                       {"bootstrap", o.fit.bootstrap},
                       {"seed", o.fit.seed},
                       {"includeUnconverged", o.includeUnconverged}};
    doc["uncertainties"] =
        "covarianceError: ceres::Covariance at the best fit, scaled by max(1, chi2/dof); "
        "bootstrapError: standard deviation over bootstrap replicates of the points";
    json excludedJson = json::object(), excludedLines = json::object();
    for (const auto& [why, lines] : excluded) {
        excludedJson[why] = lines.size();
        excludedLines[why] = lines;
    }
    doc["rows"] = {{"total", sel.total},
                   {"used", r.points.size()},
                   {"excluded", excludedJson},
                   {"excludedLines", excludedLines},
                   {"skipped", skippedRows}};
    doc["points"] = {{"inertial", r.inertialPoints}, {"quasiStatic", r.quasiStaticPoints}};
    json params = json::object();
    for (std::size_t k = 0; k < CollapseFit::parameterCount; ++k) {
        params[CollapseFit::parameterNames()[k]] = estimateJson(par[k]);
    }
    doc["parameters"] = params;
    for (int br = 0; br < 2; ++br) {
        json list = json::array();
        for (const auto& c : br == 0 ? r.kInertial : r.kQuasiStatic) {
            list.push_back({{"group", c.group},
                            {"points", c.points},
                            {"k", std::pow(10.0, c.log10k.value)},
                            {"log10k", estimateJson(c.log10k)}});
        }
        doc["k"][br == 0 ? "inertial" : "quasiStatic"] = list;
    }
    doc["scatterDecades"] = {{"inertial", r.scatterInertial},
                             {"quasiStatic", r.scatterQuasiStatic},
                             {"overall", r.scatterOverall}};
    doc["chi2"] = r.chi2;
    doc["dof"] = r.dof;
    doc["covarianceAvailable"] = r.covarianceAvailable;
    doc["covarianceNote"] = r.covarianceNote;
    doc["notes"] = r.notes;
    doc["bootstrap"] = {{"requested", r.bootstrapRequested},
                        {"succeeded", r.bootstrapSucceeded},
                        {"seed", o.fit.seed}};
    json laws;
    laws["kInertialVsGroup"] = nullptr;
    if (r.kInertialLaw) {
        laws["kInertialVsGroup"] = lawJson(*r.kInertialLaw);
        laws["kInertialVsGroup"]["exponentBootstrapError"] = r.kInertialLawBootstrapError;
    }
    laws["quasiStaticFluxVsGroup"] = nullptr;
    if (qs.fit) {
        laws["quasiStaticFluxVsGroup"] = lawJson(*qs.fit);
        laws["quasiStaticFluxVsGroup"]["phi"] = qs.phi;
        laws["quasiStaticFluxVsGroup"]["gammaStar"] = qs.gammaStar;
    } else if (!qs.note.empty()) {
        laws["quasiStaticFluxVsGroupNote"] = qs.note;
    }
    doc["powerLaws"] = laws;
    const fs::path jsonPath = o.output / "collapseFit.json";
    pendular::io::AtomicFile::write(jsonPath, doc.dump(2) + "\n");
    std::cout << appName << ": wrote " << jsonPath.string() << '\n';
    if (o.plots) plot(o, table, sel, r, qs);
}

}  // namespace

int main(int argc, char** argv) {
    return pendular::io::runGuarded(appName, [&] {
        const auto options = parse(argc, argv);
        if (options) run(*options);
        return 0;
    });
}
