// regimeMap: runs a parameter sweep (a regime map) over a solver, locally or on MPI ranks.
#include <cstdlib>
#include <iostream>

#include "io/Application.hpp"
#include "io/CaseLock.hpp"
#include "io/InputError.hpp"
#include "sweep/LocalPool.hpp"
#include "sweep/Sweep.hpp"
#ifdef PENDULAR_HAVE_MPI
#include <mpi.h>

#include "sweep/MpiPool.hpp"
#endif

namespace {

/// Whether mpirun (OpenMPI, or another PMI launcher) started this process.
bool launchedByMpirun() {
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") ||
           std::getenv("PMI_RANK");
}

}  // namespace

int main(int argc, char** argv) {
    using namespace pendular;
    namespace po = boost::program_options;
    bool mpi = false;
#ifdef PENDULAR_HAVE_MPI
    if (launchedByMpirun()) {
        setenv("OMPI_MCA_mpi_warn_on_fork", "0", 0);  // points run in forked children
        MPI_Init(&argc, &argv);
        mpi = true;
        if (sweep::MpiPool::rank() != 0) {
            sweep::MpiPool::serve();
            MPI_Finalize();
            return 0;
        }
    }
#endif
    po::options_description extra("regimeMap");
    // clang-format off
    extra.add_options()
        ("dict", po::value<std::string>()->value_name("FILE"),
         "sweep description (default <case>/system/sweepDict)")
        ("jobs", po::value<int>()->default_value(1)->value_name("J"),
         "points at once on this machine, without mpirun (each uses run.threads threads)")
        ("retry-failed", po::bool_switch(), "run the points that failed before again");
    // clang-format on
#ifdef PENDULAR_HAVE_MPI
    std::unique_ptr<sweep::MpiPool> ranks;
    if (mpi) ranks = std::make_unique<sweep::MpiPool>();
    struct Shutdown {
        sweep::MpiPool* pool;
        ~Shutdown() {
            if (pool) {
                pool->shutdown();
                MPI_Finalize();
            }
        }
    } shutdown{ranks.get()};
#else
    if (launchedByMpirun()) {
        std::cerr << "regimeMap: error: this build has no MPI (configure with OpenMPI installed); "
                     "run without mpirun, with --jobs J\n";
        return 2;
    }
#endif
    return io::runApplication(
        argc, argv, "regimeMap",
        "Runs the sweep that <case>/system/sweepDict describes: every combination of its values "
        "as its own case under points/, largest estimated cost first, with one table of "
        "results in postProcessing/sweep.csv and sweep.h5 (sweep.<suffix>.csv for a --dict "
        "sweepDict.<suffix>). Under mpirun the points go to the "
        "ranks; a rerun continues a sweep where it stopped.",
        extra, {.restart = false, .dryRun = true},
        [&](const io::CommandLineOptions& o, const po::variables_map& vm) {
            sweep::Sweep::Options so;
            so.caseDir = o.caseDir;
            if (vm.count("dict")) {
                so.dictFile = vm["dict"].as<std::string>();
                if (so.dictFile.empty())
                    throw io::InputError(
                        "--dict '' names no file (allowed: the path of a sweep description; "
                        "without --dict, <case>/system/sweepDict)");
            }
            so.retryFailed = vm["retry-failed"].as<bool>();
            // Each job is a process of run.threads threads: beyond maxJobs a machine is
            // oversubscribed many times over (and the processes could exhaust its limits).
            constexpr int maxJobs = 256;
            const int jobs = vm["jobs"].as<int>();
            if (jobs < 1 || jobs > maxJobs)
                throw io::InputError(
                    "--jobs " + std::to_string(jobs) +
                    " is out of range (allowed: 1 <= J <= " + std::to_string(maxJobs) + ")");
            if (!o.overrides.empty())
                throw io::InputError(
                    "regimeMap takes no --set: vary keys in system/sweepDict, or set "
                    "them in the base case");
            sweep::Sweep s(so);
            if (o.dryRun) {
                s.describe(std::cout, io::CaseLock::holder(o.caseDir));
                return;
            }
            const auto lock = io::CaseLock::acquire(o.caseDir, "regimeMap");
            sweep::LocalPool local(jobs);
            sweep::WorkerPool* pool = &local;
#ifdef PENDULAR_HAVE_MPI
            if (ranks) pool = ranks.get();
#endif
            const int failed = s.run(*pool, std::cout);
            std::cout << "regimeMap: results in " << s.tablePath(".csv").string() << " and "
                      << s.tablePath(".h5").filename().string() << "\n";
            if (failed > 0)
                throw std::runtime_error(std::to_string(failed) +
                                         " point(s) failed (see the status and message columns of "
                                         "sweep.csv); rerun with --retry-failed after fixing them");
        });
}
