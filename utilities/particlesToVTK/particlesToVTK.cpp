// particlesToVTK: ParaView snapshot of a checkpoint (like OpenFOAM's foamToVTK).
//
// Reads <case>/checkpoint/state.h5 (or --checkpoint FILE) and writes particles_<step>.vtp,
// bridges_<step>.vtp and the particles.pvd/bridges.pvd collections into <case>/VTK/checkpoint
// (or --output DIR), with the fields of a run's own snapshots (io::VtkWriter). L_p,0 for
// liquidRelative comes from the case's liquid.epsilon and particles.diameter (Eq. 37).
#include <iostream>
#include <numbers>

#include "contact/LinearSpringDashpot.hpp"
#include "io/Application.hpp"
#include "io/CaseDictionary.hpp"
#include "io/CheckpointFile.hpp"
#include "io/VtkWriter.hpp"
#include "run/StateCheckpoint.hpp"

int main(int argc, char** argv) {
    using namespace pendular;
    namespace po = boost::program_options;
    po::options_description extra("particlesToVTK");
    // clang-format off
    extra.add_options()
        ("checkpoint", po::value<std::string>()->value_name("FILE"),
         "checkpoint to convert (default <case>/checkpoint/state.h5)")
        ("output", po::value<std::string>()->value_name("DIR"),
         "output directory (default <case>/VTK/checkpoint)");
    // clang-format on
    return io::runApplication(
        argc, argv, "particlesToVTK",
        "Writes the particles and liquid bridges of a checkpoint as ParaView .vtp files with "
        ".pvd collections.",
        extra, [](const io::CommandLineOptions& o, const po::variables_map& vm) {
            const std::filesystem::path file =
                vm.count("checkpoint") ? std::filesystem::path(vm["checkpoint"].as<std::string>())
                                       : o.caseDir / "checkpoint" / "state.h5";
            const std::filesystem::path output =
                vm.count("output") ? std::filesystem::path(vm["output"].as<std::string>())
                                   : o.caseDir / "VTK" / "checkpoint";
            const auto dict = io::CaseDictionary::read(o.caseDir, o.overrides);
            const double d = dict.contains("particles.diameter")
                                 ? dict.getReal("particles.diameter", core::Range::positive())
                                 : 1e-3;
            const double epsilon = dict.contains("liquid.epsilon")
                                       ? dict.getReal("liquid.epsilon", core::Range::positive())
                                       : 0.0;
            const double lp0 = 0.5 * std::numbers::pi * epsilon * d * d * d;

            const auto checkpoint = io::CheckpointFile::open(file);
            // The contact model plays no part in a snapshot; the skin must match the file's.
            const contact::LinearSpringDashpot contact({1.0, 1.0, 1.0, 0.0});
            const double skin = checkpoint.doubleAttribute("neighbour/skin");
            const solver::DemSolver dem =
                run::StateCheckpoint::loadSolver(checkpoint, contact, 0.0, {1.0, skin, 0, 1});
            io::VtkWriter vtk(output);
            const int index = static_cast<int>(dem.stepCount());
            vtk.writeSnapshot(index, dem.time(), dem.particles(), dem.box(), dem.neighbours(), lp0);
            std::cout << "particlesToVTK: " << dem.particles().size()
                      << " particles at t = " << dem.time() << " s (step " << index << ") -> "
                      << output.string() << "/particles.pvd, bridges.pvd\n";
        });
}
