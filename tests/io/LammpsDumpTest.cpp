// Tests of LammpsDump: LAMMPS text dumps (custom and local) read snapshot by snapshot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <string>

#include "TempDirectory.hpp"
#include "io/InputError.hpp"
#include "io/LammpsDump.hpp"

namespace pendular::io {
namespace {

using test::TempDirectory;
using ::testing::HasSubstr;

std::filesystem::path write(const TempDirectory& dir, const std::string& text) {
    const auto file = dir.path() / "test.dump";
    std::ofstream(file) << text;
    return file;
}

const char* twoSnapshots =
    "ITEM: TIME\n0.5\nITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\n"
    "ITEM: BOX BOUNDS ff ff pp\n-1 1\n-2 2\n0 4\n"
    "ITEM: ATOMS id x y z radius f_wet[1]\n"
    "1 0.1 0.2 0.3 0.5 1e-9\n2 -0.1 -0.2 3.9 0.5 0\n"
    "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ENTRIES\n1\n"
    "ITEM: BOX BOUNDS xy xz yz pp pp pp\n-0.5 10.5 0.5\n0 10 -0.5\n0 10 0\n"
    "ITEM: ENTRIES c_b[1] c_b[2] c_b[3]\n1 2 3e-12\n";

TEST(LammpsDump, ReadsSnapshotsWithTheirColumnsTimesAndBoxes) {
    TempDirectory dir;
    LammpsDump dump(write(dir, twoSnapshots));
    auto a = dump.next();
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(a->step, 100);
    ASSERT_TRUE(a->time.has_value());
    EXPECT_EQ(*a->time, 0.5);
    EXPECT_EQ(a->rows(), 2u);
    ASSERT_TRUE(a->column("f_wet[1]").has_value());
    EXPECT_EQ(a->at(0, *a->column("f_wet[1]")), 1e-9);
    EXPECT_EQ(a->at(1, *a->column("z")), 3.9);
    EXPECT_FALSE(a->column("vx").has_value());
    EXPECT_FALSE(a->box.periodic[0]);
    EXPECT_TRUE(a->box.periodic[2]);
    EXPECT_EQ(a->box.lo, Vec3(-1, -2, 0));
    EXPECT_EQ(a->box.hi, Vec3(1, 2, 4));

    auto b = dump.next();
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(b->step, 200);
    EXPECT_FALSE(b->time.has_value());
    EXPECT_EQ(b->rows(), 1u);
    EXPECT_EQ(b->at(0, 2), 3e-12);
    // A triclinic dump gives the bounding box and the tilts xy = 0.5, xz = -0.5, yz = 0, one per
    // line: the cell is x from -0.5 - min(0, xy, xz, xy + xz) = 0 to 10.5 - max(...) = 10.
    EXPECT_EQ(b->box.xy, 0.5);
    EXPECT_EQ(b->box.xz, -0.5);
    EXPECT_EQ(b->box.yz, 0.0);
    EXPECT_EQ(b->box.lo, Vec3(0.0, 0.0, 0.0));
    EXPECT_EQ(b->box.hi, Vec3(10.0, 10.0, 10.0));
    EXPECT_FALSE(dump.next().has_value());
}

TEST(LammpsDump, MinimumImageOverThePeriodicDirectionsOnly) {
    LammpsDump::Box box;
    box.lo = Vec3(0, 0, 0);
    box.hi = Vec3(10, 10, 10);
    box.periodic[2] = true;
    // z periodic: 9 -> -1; x, y not periodic: kept.
    EXPECT_EQ(box.minimumImage(Vec3(9, 9, 9)), Vec3(9, 9, -1));
    // A tilted cell: crossing y shifts x by xy.
    box.periodic[1] = true;
    box.xy = 2.0;
    EXPECT_EQ(box.minimumImage(Vec3(1, 8, 0)), Vec3(-1, -2, 0));
}

TEST(LammpsDump, MalformedInputNamesTheFileAndLine) {
    TempDirectory dir;
    const auto expectError = [&](const std::string& text, const std::string& what) {
        LammpsDump dump(write(dir, text));
        try {
            while (dump.next()) {
            }
            ADD_FAILURE() << "no error for: " << text;
        } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr("test.dump, line"));
            EXPECT_THAT(e.what(), HasSubstr(what));
        }
    };
    expectError("ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x\n1 2 3\n",
                "3 values for 2 columns");
    expectError("ITEM: TIMESTEP\nabc\n", "not a finite number");
    expectError("ITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id\n1\n", "before ITEM: TIMESTEP");
    expectError("ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n2\nITEM: ATOMS id\n1\n", "ends inside");
    expectError("hello\n", "expected an ITEM: line");
    expectError("ITEM: TIMESTEP\n1\nITEM: WHATEVER\n", "unknown section");
}

TEST(LammpsDump, RefusesWhatIsNotARegularFileWithoutOpeningIt) {
    TempDirectory dir;
    const auto fifo = dir.path() / "fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_THROW(LammpsDump{fifo}, InputError);  // would block in open() otherwise
    EXPECT_THROW(LammpsDump{dir.path() / "missing"}, InputError);
    EXPECT_THROW(LammpsDump{dir.path()}, InputError);
}

}  // namespace
}  // namespace pendular::io
