// A writer that fails part way (a full disk) leaves the old file as it was and no temporary file
// behind: AtomicFile and the writers that replace files through it, CheckpointWriter
// (checkpoint/state.h5.tmp), TableWriter (sweep.h5.tmp, sweep.csv.tmp) and VtkWriter. The full
// disk is a file size limit (RLIMIT_FSIZE: writes beyond it fail with EFBIG, as they fail with
// ENOSPC on a full disk), so that the test needs no root; limits from 0 bytes (the file is
// created, nothing can be written into it: the 0-byte state.h5.tmp of a full disk) to one that
// lets the writer get far.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "TempDirectory.hpp"
#include "io/AtomicFile.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/OutputFile.hpp"
#include "io/TableWriter.hpp"
#include "io/VtkWriter.hpp"

namespace pendular::io {
namespace {

namespace fs = std::filesystem;

// The files below dir whose names end in .tmp.
std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().extension() == ".tmp") found.push_back(fs::relative(e.path(), dir).string());
    return found;
}

const std::string oldContent = "the previous file\n";

// write() under each file size limit, in a child process (the limit stays there, and so does
// HDF5's state after a failed write, which crashes its exit-time cleanup; the child leaves with
// _exit): it must throw, leave no .tmp and leave the file it replaces (target, below the
// directory) with its old content. Without a limit it succeeds and replaces the file.
void expectNoTemporaryOnFailure(const std::string& what, const fs::path& target,
                                const std::function<void(const fs::path&)>& write) {
    for (const rlim_t limit : {0, 100, 1000, 3000, 10000}) {
        const test::TempDirectory dir;
        dir.write(target.string(), oldContent);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            std::signal(SIGXFSZ, SIG_IGN);  // a write beyond the limit fails with EFBIG
            rlimit size{};
            ::getrlimit(RLIMIT_FSIZE, &size);
            size.rlim_cur = limit;
            ::setrlimit(RLIMIT_FSIZE, &size);
            try {
                write(dir.path());
            } catch (const std::runtime_error&) {
                ::_exit(0);
            }
            ::_exit(1);
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
            << what << ": no failure at a limit of " << limit << " bytes (status " << status << ")";
        EXPECT_EQ(temporaries(dir.path()), std::vector<std::string>{})
            << what << " left a temporary at a limit of " << limit << " bytes";
        EXPECT_EQ(test::TempDirectory::read(dir.path() / target), oldContent)
            << what << " changed the old file at a limit of " << limit << " bytes";
    }
    const test::TempDirectory dir;
    dir.write(target.string(), oldContent);
    EXPECT_NO_THROW(write(dir.path())) << what;
    EXPECT_EQ(temporaries(dir.path()), std::vector<std::string>{}) << what;
    EXPECT_NE(test::TempDirectory::read(dir.path() / target), oldContent) << what;
}

TEST(WriterTemporaries, CheckpointWriterOnAFullDisk) {
    expectNoTemporaryOnFailure("CheckpointWriter", "checkpoint/state.h5", [](const fs::path& dir) {
        CheckpointWriter writer(dir / "checkpoint" / "state.h5");
        writer.putDoubles("particles/x", std::vector<double>(2000, 0.5));
        writer.putInt64Attribute("step", 7);
        writer.commit();
    });
}

TEST(WriterTemporaries, TableWriterOnAFullDisk) {
    const auto table = [] {
        TableWriter t(
            {{"point", TableWriter::Kind::text}, {"qcondStar", TableWriter::Kind::number}});
        for (int r = 0; r < 2000; ++r) t.addRow({"phi0.5_" + std::to_string(r), 0.25 * r});
        return t;
    }();
    expectNoTemporaryOnFailure("TableWriter::writeH5", "sweep.h5",
                               [&](const fs::path& dir) { table.writeH5(dir / "sweep.h5"); });
    expectNoTemporaryOnFailure("TableWriter::writeCsv", "sweep.csv",
                               [&](const fs::path& dir) { table.writeCsv(dir / "sweep.csv"); });
}

TEST(WriterTemporaries, AtomicFileOnAFullDisk) {
    expectNoTemporaryOnFailure(
        "AtomicFile", "postProcessing/summary.json", [](const fs::path& dir) {
            AtomicFile::write(dir / "postProcessing" / "summary.json", std::string(20000, 'x'));
        });
}

TEST(WriterTemporaries, VtkWriterOnAFullDisk) {
    // Lines that zlib cannot squeeze much (every coordinate differs), far beyond the limits.
    std::vector<VtkWriter::BridgeLine> lines;
    for (int k = 0; k < 2000; ++k) {
        const double a = 1.0 + 1e-3 * k;
        lines.push_back({k, k + 1, Eigen::Vector3d(a, a * a, 1.0 / a),
                         Eigen::Vector3d(a * 3.7, 1.0 / (a * a), a * 0.3), 1e-12 * a});
    }
    expectNoTemporaryOnFailure("VtkWriter", "VTK/bridges_1.vtp", [&](const fs::path& dir) {
        VtkWriter(dir / "VTK").writeBridges(1, 0.5, lines);
    });
}

// AtomicFile::replace directly: the old file, or the new one, never a mixture, and no temporary.
TEST(WriterTemporaries, AFailingProducerOrRenameLeavesTheOldFile) {
    const test::TempDirectory dir;
    const fs::path path = dir.path() / "out.txt";
    AtomicFile::write(path, "old\n");
    EXPECT_THROW(AtomicFile::replace(path,
                                     [](const fs::path& tmp) {
                                         OutputFile out(tmp, OutputFile::Mode::truncate);
                                         out.write("half of the new");
                                         throw std::runtime_error("the writer fails");
                                     }),
                 std::runtime_error);
    EXPECT_EQ(test::TempDirectory::read(path), "old\n");
    EXPECT_EQ(temporaries(dir.path()), std::vector<std::string>{});

    // A rename that fails (the target is a non-empty directory): the temporary goes too.
    const fs::path blocked = dir.path() / "blocked";
    dir.write("blocked/keep", "x");
    EXPECT_THROW(AtomicFile::write(blocked, "new\n"), std::runtime_error);
    EXPECT_TRUE(fs::is_directory(blocked));
    EXPECT_EQ(temporaries(dir.path()), std::vector<std::string>{});

    AtomicFile::write(path, "new\n");
    EXPECT_EQ(test::TempDirectory::read(path), "new\n");
    EXPECT_EQ(temporaries(dir.path()), std::vector<std::string>{});
}

}  // namespace
}  // namespace pendular::io
