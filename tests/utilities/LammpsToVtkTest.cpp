// lammpsToVTK end to end: a hand-written atom dump and bridge dump become ParaView snapshots.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>

#include "RunUtility.hpp"

namespace pendular::utilities::test {
namespace {

using ::testing::HasSubstr;

vtkSmartPointer<vtkPolyData> readPolyData(const std::filesystem::path& file) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0u) << file;
    return reader->GetOutput();
}

// Two atoms near the two ends of a box periodic in z (a drum's axis), bridged across it.
const char* atoms =
    "ITEM: TIMESTEP\n40\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff pp\n"
    "-1 1\n-1 1\n0 10\n"
    "ITEM: ATOMS id x y z radius vx vy vz f_wet[1] f_wet[2] f_wet[3] f_wet[4]\n"
    "2 0.0 0.0 9.6 0.25 1 2 3 4e-12 0.5 5e-12 1\n"
    "1 0.0 0.0 0.1 0.25 0 0 0 2e-12 0.25 3e-12 1\n";
const char* bridges =
    "ITEM: TIMESTEP\n40\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS ff ff pp\n"
    "-1 1\n-1 1\n0 10\nITEM: ENTRIES c_b[1] c_b[2] c_b[3]\n2 1 2e-12\n";

TEST(LammpsToVtk, ConvertsAtomsAndBridgesWithPendularsFieldNames) {
    TempCase dir;
    std::ofstream(dir.path() / "atoms.dump") << atoms;
    std::ofstream(dir.path() / "bridges.dump") << bridges;
    const auto out = dir.path() / "VTK";
    const auto r =
        runUtility("lammpsToVTK", "--dump '" + (dir.path() / "atoms.dump").string() +
                                      "' --bridges '" + (dir.path() / "bridges.dump").string() +
                                      "' --fix wet --bridge-compute b --timestep 0.5 "
                                      "--output '" +
                                      out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("1 snapshot(s), 1 with bridges"));
    auto p = readPolyData(out / "particles_40.vtp");
    ASSERT_EQ(p->GetNumberOfPoints(), 2);
    auto* pd = p->GetPointData();
    EXPECT_EQ(pd->GetArray("id")->GetComponent(0, 0), 1.0);  // sorted by id
    EXPECT_EQ(pd->GetArray("liquid")->GetComponent(1, 0), 4e-12);
    EXPECT_EQ(pd->GetArray("liquidRelative")->GetComponent(0, 0), 0.25);
    EXPECT_EQ(pd->GetArray("liquidWithBridges")->GetComponent(1, 0), 5e-12);
    EXPECT_EQ(pd->GetArray("bridges")->GetComponent(0, 0), 1.0);
    EXPECT_EQ(pd->GetArray("velocity")->GetComponent(1, 2), 3.0);
    EXPECT_EQ(pd->GetArray("temperature"), nullptr);  // not dumped, not invented
    EXPECT_EQ(p->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0), 20.0);

    // The bridge runs from atom 1 (smaller id) to its side of atom 2: z 0.1 -> -0.4.
    auto b = readPolyData(out / "bridges_40.vtp");
    ASSERT_EQ(b->GetNumberOfCells(), 1);
    EXPECT_EQ(b->GetCellData()->GetArray("bridgeVolume")->GetComponent(0, 0), 2e-12);
    EXPECT_EQ(b->GetPoint(0)[2], 0.1);
    EXPECT_NEAR(b->GetPoint(1)[2], -0.4, 1e-12);
    EXPECT_TRUE(std::filesystem::exists(out / "particles.pvd"));
    EXPECT_TRUE(std::filesystem::exists(out / "bridges.pvd"));
}

TEST(LammpsToVtk, AMissingColumnOrBadMapIsAnInputError) {
    TempCase dir;
    std::ofstream(dir.path() / "atoms.dump") << atoms;
    const std::string dump = "--dump '" + (dir.path() / "atoms.dump").string() + "' --output '" +
                             (dir.path() / "VTK").string() + "'";
    auto r = runUtility("lammpsToVTK", dump + " --map temperature=f_heat");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("--map temperature names a column it does not have"));
    r = runUtility("lammpsToVTK", dump + " --map velocity=vx");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("takes 3 column name(s)"));
    r = runUtility("lammpsToVTK", dump + " --map colour=vx");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.output, HasSubstr("unknown field 'colour'"));
    r = runUtility("lammpsToVTK",
                   dump + " --bridges '" + (dir.path() / "atoms.dump").string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.output, HasSubstr("no column for bridgeA"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "VTK" / "bridges.pvd"));
}

}  // namespace
}  // namespace pendular::utilities::test
