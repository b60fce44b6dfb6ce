// A writer that fails part way (a full disk) leaves no temporary file behind: CheckpointWriter
// (checkpoint/state.h5.tmp), TableWriter (sweep.h5.tmp, sweep.csv.tmp) and AtomicFile. The full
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
#include "io/TableWriter.hpp"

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

// write() under each file size limit, in a child process (the limit stays there, and so does
// HDF5's state after a failed write, which crashes its exit-time cleanup; the child leaves with
// _exit): it must throw, and leave no .tmp. Without a limit it succeeds.
void expectNoTemporaryOnFailure(const std::string& what,
                                const std::function<void(const fs::path&)>& write) {
    for (const rlim_t limit : {0, 100, 1000, 3000, 10000}) {
        const test::TempDirectory dir;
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
    }
    const test::TempDirectory dir;
    EXPECT_NO_THROW(write(dir.path())) << what;
    EXPECT_EQ(temporaries(dir.path()), std::vector<std::string>{}) << what;
}

TEST(WriterTemporaries, CheckpointWriterOnAFullDisk) {
    expectNoTemporaryOnFailure("CheckpointWriter", [](const fs::path& dir) {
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
    expectNoTemporaryOnFailure("TableWriter::writeH5",
                               [&](const fs::path& dir) { table.writeH5(dir / "sweep.h5"); });
    expectNoTemporaryOnFailure("TableWriter::writeCsv",
                               [&](const fs::path& dir) { table.writeCsv(dir / "sweep.csv"); });
}

TEST(WriterTemporaries, AtomicFileOnAFullDisk) {
    expectNoTemporaryOnFailure("AtomicFile", [](const fs::path& dir) {
        AtomicFile::write(dir / "postProcessing" / "summary.json", std::string(20000, 'x'));
    });
}

}  // namespace
}  // namespace pendular::io
