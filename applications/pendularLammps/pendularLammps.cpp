// pendular-lammps: LAMMPS (Debian's liblammps) with pendular's styles, run like lmp:
//     mpirun -np 2 pendular-lammps -in in.case
// A thin main(): the LAMMPS instance, pendular's styles registered before the input is read
// (libsrc/lammps/StyleRegistration), and -h, which LAMMPS handles inside its constructor and
// ends with exit(): pendular's styles are printed after LAMMPS's help by an exit handler.
// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <input.h>
#include <lammps.h>
#include <mpi.h>
// clang-format on

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/Version.hpp"
#include "lammps/StyleRegistration.hpp"

namespace {

bool asksForHelp(int argc, char** argv) {
    for (int a = 1; a < argc; ++a)
        if (std::strcmp(argv[a], "-h") == 0 || std::strcmp(argv[a], "-help") == 0) return true;
    return false;
}

void printPendularStyles() {
    std::printf("\n* pendular styles (pendular %s, added by pendular-lammps; docs/lammps.md)\n\n",
                pendular::version);
    for (const auto& s : pendular::lammps::styleNames()) std::printf("%s\n", s.c_str());
    std::printf("\n");
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (asksForHelp(argc, argv) && rank == 0) std::atexit(printPendularStyles);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    pendular::lammps::registerStyles(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
