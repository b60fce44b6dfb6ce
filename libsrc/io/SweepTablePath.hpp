// The --case/--table options of the tools that read a sweep table, and the paths they give.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>

namespace pendular::io {

/// Where a tool that reads a parameter-sweep table (plotSweep, collapseFit) finds it: the table
/// of a regime-map case is <case>/postProcessing/sweep.csv (--case DIR, default "."), or any
/// file given with --table FILE. Giving both, or a case directory that does not exist, is an
/// InputError.
class SweepTablePath {
public:
    /// --case DIR and --table FILE.
    static boost::program_options::options_description options();
    /// The table the options point at.
    static std::filesystem::path table(const boost::program_options::variables_map& vm);
    /// Where the tool's results go by default: <case>/postProcessing, or the folder of --table.
    static std::filesystem::path outputFolder(const boost::program_options::variables_map& vm);
};

}  // namespace pendular::io
