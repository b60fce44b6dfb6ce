// Tests of VtkWriter and PvdCollection: snapshots read back with VTK's own XML readers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "TempDirectory.hpp"
#include "io/PvdCollection.hpp"
#include "io/VtkWriter.hpp"

namespace pendular::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr double boxLength = 10e-3;
constexpr double shearRate = 2.0;
constexpr double radius = 0.5e-3;
constexpr double range = 0.2e-3;
constexpr double referenceFilm = 4e-11;

// Expected per-particle values, by id, computed by the test rather than by the writer.
struct Expected {
    int contacts = 0;
    int bridges = 0;
    double withBridges = 0.0;
};

// A bridge set by hand: share is what goes to particle a.
struct HandBridge {
    std::int64_t a, b;
    double volume, share;
};

/// A few particles in a sheared Lees–Edwards box with a built Verlet list; contacts and bridges
/// are set by hand in the history, one bridge across the boundary y = H.
class SmallState {
public:
    SmallState() : box(boxLength, shearRate), list(0.1e-3) {
        box.setOffset(3e-3);
        // Ids out of order, so the file order (by id) differs from the memory order.
        add(7, {5.0e-3, 5.0e-3, 5e-3});
        add(2, {5.9e-3, 5.0e-3, 5e-3});   // touches 7
        add(5, {5.9e-3, 5.95e-3, 5e-3});  // touches 2
        add(3, {2.0e-3, 9.8e-3, 5e-3});   // touches 9 through y = H (image of 9 at x + Δ)
        add(9, {9.3e-3, 0.2e-3, 5e-3});
        add(0, {8.0e-3, 3.0e-3, 2e-3});  // alone
        list.build(p, box, 0.0, range);

        touch(7, 2);
        touch(2, 5);
        touch(3, 9);
        // Bridge of 7 and 2: 7 has the lower index, so the share of 2 tests the orientation.
        bridge({2, 7, 2e-11, 0.3});
        bridge({3, 9, 5e-11, 0.6});
        // A bridge without liquid counts nowhere.
        history(2, 5).hasBridge = true;
    }

    neighbour::PairHistory& history(std::int64_t a, std::int64_t b) {
        const std::size_t i = index(a), j = index(b);
        const std::size_t lo = std::min(i, j), hi = std::max(i, j);
        const auto offsets = list.offsets();
        for (std::uint32_t k = offsets[lo]; k < offsets[lo + 1]; ++k) {
            if (list.neighbours()[k] == hi) return list.history()[k];
        }
        throw std::logic_error("pair not listed");
    }

    void touch(std::int64_t a, std::int64_t b) {
        history(a, b).touched = true;
        ++expected[a].contacts;
        ++expected[b].contacts;
    }

    void bridge(const HandBridge& hb) {
        auto& h = history(hb.a, hb.b);
        h.hasBridge = true;
        h.bridgeVolume = hb.volume;
        // bridgeRatio is the share of the lower-index particle of the list pair.
        h.bridgeRatio = index(hb.a) < index(hb.b) ? hb.share : 1.0 - hb.share;
        ++expected[hb.a].bridges;
        ++expected[hb.b].bridges;
        expected[hb.a].withBridges += hb.share * hb.volume;
        expected[hb.b].withBridges += (1.0 - hb.share) * hb.volume;
        bridges.push_back(hb);
    }

    std::size_t index(std::int64_t id) const {
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.id()[i] == id) return i;
        throw std::logic_error("no such id");
    }

    core::Particles p;
    core::LeesEdwardsBox box;
    neighbour::VerletList list;
    std::map<std::int64_t, Expected> expected;
    std::vector<HandBridge> bridges;

private:
    void add(std::int64_t id, const Vec3& x) {
        const std::size_t i = p.add(id, x, radius, 1000.0);
        const double s = static_cast<double>(id + 1);
        p.velocity()[i] = Vec3(0.01 * s, -0.002 * s, 0.003);
        p.angularVelocity()[i] = Vec3(1.5 * s, -2.0, 0.25 * s);
        p.liquid()[i] = (id == 0) ? 0.0 : 1e-11 * s;
        p.temperature()[i] = 0.1 * s;
        expected[id].withBridges = p.liquid()[i];
    }
};

vtkSmartPointer<vtkPolyData> readPolyData(const std::filesystem::path& file) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0u) << file;
    vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
    return data;
}

std::set<std::string> arrayNames(vtkFieldData* data) {
    std::set<std::string> names;
    for (int a = 0; a < data->GetNumberOfArrays(); ++a) names.insert(data->GetArrayName(a));
    return names;
}

// (file, time) of every DataSet in a .pvd, parsed with VTK's XML parser.
std::vector<std::pair<std::string, double>> pvdEntries(const std::filesystem::path& file) {
    vtkSmartPointer<vtkXMLDataElement> root;
    root.TakeReference(vtkXMLUtilities::ReadElementFromFile(file.c_str()));
    EXPECT_NE(root, nullptr) << file;
    if (!root) return {};
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    EXPECT_NE(collection, nullptr);
    if (!collection) return {};
    std::vector<std::pair<std::string, double>> entries;
    for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
        vtkXMLDataElement* e = collection->GetNestedElement(k);
        EXPECT_STREQ(e->GetName(), "DataSet");
        entries.emplace_back(e->GetAttribute("file"), std::stod(e->GetAttribute("timestep")));
    }
    return entries;
}

// The XML header of a .vtp (everything before the raw appended data).
std::string vtpHeader(const std::filesystem::path& file) {
    const std::string text = test::TempDirectory::read(file);
    return text.substr(0, text.find("<AppendedData") + 40);
}

void expectCompressedAppended(const std::filesystem::path& file) {
    const std::string header = vtpHeader(file);
    EXPECT_THAT(header, HasSubstr("<VTKFile type=\"PolyData\""));
    EXPECT_THAT(header, HasSubstr("compressor=\"vtkZLibDataCompressor\""));
    EXPECT_THAT(header, HasSubstr("header_type=\"UInt64\""));
    EXPECT_THAT(header, HasSubstr("<AppendedData encoding=\"raw\">"));
    EXPECT_THAT(header, HasSubstr("format=\"appended\""));
    EXPECT_THAT(header, Not(HasSubstr("format=\"ascii\"")));
    EXPECT_THAT(header, Not(HasSubstr("format=\"binary\"")));
}

double timeValue(vtkPolyData* data) {
    vtkDataArray* t = data->GetFieldData()->GetArray("TimeValue");
    EXPECT_NE(t, nullptr);
    return t ? t->GetComponent(0, 0) : -1.0;
}

TEST(VtkWriterTest, ParticlesReadBackEqualTheStateById) {
    test::TempDirectory dir;
    SmallState s;
    VtkWriter writer(dir.path() / "VTK");
    writer.writeParticles(4, 0.125, s.p, s.box, s.list, referenceFilm);

    const auto file = dir.path() / "VTK" / "particles_4.vtp";
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
    expectCompressedAppended(file);
    auto data = readPolyData(file);
    const vtkIdType n = data->GetNumberOfPoints();
    ASSERT_EQ(n, 6);
    EXPECT_EQ(data->GetNumberOfVerts(), 6);
    EXPECT_EQ(data->GetNumberOfCells(), 6);
    EXPECT_DOUBLE_EQ(timeValue(data), 0.125);

    vtkPointData* pd = data->GetPointData();
    EXPECT_EQ(arrayNames(pd),
              (std::set<std::string>{"id", "radius", "velocity", "fluctuatingVelocity",
                                     "angularVelocity", "liquid", "liquidRelative",
                                     "liquidWithBridges", "temperature", "contacts", "bridges"}));
    vtkDataArray* id = pd->GetArray("id");
    ASSERT_NE(id, nullptr);
    EXPECT_EQ(id->GetDataType(), VTK_TYPE_INT64);
    EXPECT_EQ(pd->GetArray("contacts")->GetDataType(), VTK_INT);
    EXPECT_EQ(pd->GetArray("bridges")->GetDataType(), VTK_INT);
    for (const char* name : {"radius", "velocity", "liquid", "temperature"}) {
        EXPECT_EQ(pd->GetArray(name)->GetDataType(), VTK_DOUBLE) << name;
    }
    EXPECT_EQ(data->GetPoints()->GetDataType(), VTK_DOUBLE);
    for (const char* name : {"velocity", "fluctuatingVelocity", "angularVelocity"}) {
        EXPECT_EQ(pd->GetArray(name)->GetNumberOfComponents(), 3) << name;
    }

    // Point k of each vertex cell is point k, and the points are sorted by id.
    vtkNew<vtkIdList> cell;
    std::int64_t previous = -1;
    for (vtkIdType k = 0; k < n; ++k) {
        data->GetCellPoints(k, cell);
        ASSERT_EQ(cell->GetNumberOfIds(), 1);
        EXPECT_EQ(cell->GetId(0), k);

        const auto pid = static_cast<std::int64_t>(id->GetComponent(k, 0));
        EXPECT_GT(pid, previous);
        previous = pid;
        const std::size_t i = s.index(pid);
        const Vec3& x = s.p.position()[i];
        const Vec3& v = s.p.velocity()[i];
        const Vec3& w = s.p.angularVelocity()[i];
        SCOPED_TRACE("id " + std::to_string(pid));

        double point[3];
        data->GetPoint(k, point);
        EXPECT_EQ(Vec3(point[0], point[1], point[2]), x);
        EXPECT_EQ(pd->GetArray("radius")->GetComponent(k, 0), radius);
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(pd->GetArray("velocity")->GetComponent(k, c), v[c]);
            EXPECT_EQ(pd->GetArray("angularVelocity")->GetComponent(k, c), w[c]);
        }
        const double u = shearRate * (x.y() - 0.5 * boxLength);
        EXPECT_DOUBLE_EQ(pd->GetArray("fluctuatingVelocity")->GetComponent(k, 0), v.x() - u);
        EXPECT_EQ(pd->GetArray("fluctuatingVelocity")->GetComponent(k, 1), v.y());
        EXPECT_EQ(pd->GetArray("fluctuatingVelocity")->GetComponent(k, 2), v.z());
        EXPECT_EQ(pd->GetArray("liquid")->GetComponent(k, 0), s.p.liquid()[i]);
        EXPECT_DOUBLE_EQ(pd->GetArray("liquidRelative")->GetComponent(k, 0),
                         s.p.liquid()[i] / referenceFilm);
        EXPECT_DOUBLE_EQ(pd->GetArray("liquidWithBridges")->GetComponent(k, 0),
                         s.expected[pid].withBridges);
        EXPECT_EQ(pd->GetArray("temperature")->GetComponent(k, 0), s.p.temperature()[i]);
        EXPECT_EQ(pd->GetArray("contacts")->GetComponent(k, 0), s.expected[pid].contacts);
        EXPECT_EQ(pd->GetArray("bridges")->GetComponent(k, 0), s.expected[pid].bridges);
    }

    // The hand-set values, spelled out: 2 touches 7 and 5 and holds 0.3 of the 7–2 bridge; the
    // empty bridge of 2–5 counts nowhere; 3 and 9 touch and bridge across y = H; 0 is alone.
    EXPECT_EQ(s.expected[2].contacts, 2);
    EXPECT_EQ(s.expected[2].bridges, 1);
    EXPECT_EQ(s.expected[5].bridges, 0);
    EXPECT_EQ(s.expected[9].contacts, 1);
    EXPECT_EQ(s.expected[0].contacts, 0);
    EXPECT_DOUBLE_EQ(s.expected[2].withBridges, 3e-11 + 0.3 * 2e-11);
}

TEST(VtkWriterTest, ZeroReferenceFilmGivesZeroRelativeLiquid) {
    test::TempDirectory dir;
    SmallState s;
    VtkWriter writer(dir.path());
    writer.writeParticles(0, 0.0, s.p, s.box, s.list, 0.0);
    auto data = readPolyData(dir.path() / "particles_0.vtp");
    vtkDataArray* relative = data->GetPointData()->GetArray("liquidRelative");
    ASSERT_EQ(relative->GetNumberOfTuples(), 6);
    for (vtkIdType k = 0; k < 6; ++k) EXPECT_EQ(relative->GetComponent(k, 0), 0.0);
}

TEST(VtkWriterTest, BridgesAreLinesDrawnShortAcrossTheLeesEdwardsBoundary) {
    test::TempDirectory dir;
    SmallState s;
    VtkWriter writer(dir.path() / "VTK");
    writer.writeBridges(4, 0.125, s.p, s.box, s.list);

    const auto file = dir.path() / "VTK" / "bridges_4.vtp";
    expectCompressedAppended(file);
    auto data = readPolyData(file);
    ASSERT_EQ(data->GetNumberOfLines(), 2);
    EXPECT_EQ(data->GetNumberOfCells(), 2);
    EXPECT_DOUBLE_EQ(timeValue(data), 0.125);
    vtkCellData* cd = data->GetCellData();
    EXPECT_EQ(arrayNames(cd), (std::set<std::string>{"bridgeVolume", "ids"}));
    vtkDataArray* ids = cd->GetArray("ids");
    ASSERT_EQ(ids->GetNumberOfComponents(), 2);
    EXPECT_EQ(ids->GetDataType(), VTK_TYPE_INT64);
    vtkDataArray* volume = cd->GetArray("bridgeVolume");

    // Sorted by the smaller id: (2, 7), then (3, 9).
    const std::vector<std::pair<std::int64_t, std::int64_t>> pairs{{2, 7}, {3, 9}};
    const std::vector<double> volumes{2e-11, 5e-11};
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; c < 2; ++c) {
        SCOPED_TRACE("bridge " + std::to_string(c));
        const auto [a, b] = pairs[static_cast<std::size_t>(c)];
        EXPECT_EQ(static_cast<std::int64_t>(ids->GetComponent(c, 0)), a);
        EXPECT_EQ(static_cast<std::int64_t>(ids->GetComponent(c, 1)), b);
        EXPECT_EQ(volume->GetComponent(c, 0), volumes[static_cast<std::size_t>(c)]);
        data->GetCellPoints(c, cell);
        ASSERT_EQ(cell->GetNumberOfIds(), 2);
        double p0[3], p1[3];
        data->GetPoint(cell->GetId(0), p0);
        data->GetPoint(cell->GetId(1), p1);
        const Vec3 start(p0[0], p0[1], p0[2]), end(p1[0], p1[1], p1[2]);
        EXPECT_EQ(start, s.p.position()[s.index(a)]);
        // Short: no longer than the reach of a listed pair.
        EXPECT_LT((end - start).norm(), 2 * radius + range);
    }

    // 7–2 inside the box: the line ends on particle 7 itself.
    data->GetCellPoints(0, cell);
    double e[3];
    data->GetPoint(cell->GetId(1), e);
    EXPECT_NEAR(e[0], 5.0e-3, 1e-15);
    EXPECT_NEAR(e[1], 5.0e-3, 1e-15);
    // 3–9 across y = H: 9 at (9.3, 0.2) mm has its image above at (9.3 + 3 − 10, 10.2) mm, so
    // the line from 3 at (2.0, 9.8) mm ends at (2.3, 10.2) mm, outside the box.
    data->GetCellPoints(1, cell);
    data->GetPoint(cell->GetId(1), e);
    EXPECT_NEAR(e[0], 2.3e-3, 1e-15);
    EXPECT_NEAR(e[1], 10.2e-3, 1e-15);
    EXPECT_NEAR(e[2], 5.0e-3, 1e-15);
}

TEST(VtkWriterTest, NoBridgesGivesAnEmptyReadableFile) {
    test::TempDirectory dir;
    SmallState s;
    for (auto& h : s.list.history()) {
        h.hasBridge = false;
        h.bridgeVolume = 0.0;
    }
    VtkWriter writer(dir.path());
    writer.writeBridges(0, 0.0, s.p, s.box, s.list);
    auto data = readPolyData(dir.path() / "bridges_0.vtp");
    EXPECT_EQ(data->GetNumberOfPoints(), 0);
    EXPECT_EQ(data->GetNumberOfLines(), 0);
}

TEST(VtkWriterTest, CollectionsListEverySnapshotWithItsTime) {
    test::TempDirectory dir;
    SmallState s;
    const auto vtk = dir.path() / "VTK";
    VtkWriter writer(vtk);
    EXPECT_FALSE(std::filesystem::exists(vtk)) << "the constructor writes nothing";

    writer.writeSnapshot(0, 0.0, s.p, s.box, s.list, referenceFilm);
    s.p.liquid()[0] = 7e-11;
    writer.writeSnapshot(1, 0.1, s.p, s.box, s.list, referenceFilm);
    writer.writeSnapshot(2, 1.0 / 3.0, s.p, s.box, s.list, referenceFilm);

    const std::vector<std::pair<std::string, double>> particles{
        {"particles_0.vtp", 0.0}, {"particles_1.vtp", 0.1}, {"particles_2.vtp", 1.0 / 3.0}};
    const std::vector<std::pair<std::string, double>> bridges{
        {"bridges_0.vtp", 0.0}, {"bridges_1.vtp", 0.1}, {"bridges_2.vtp", 1.0 / 3.0}};
    EXPECT_EQ(pvdEntries(vtk / "particles.pvd"), particles);
    EXPECT_EQ(pvdEntries(vtk / "bridges.pvd"), bridges);
    EXPECT_FALSE(std::filesystem::exists(vtk / "particles.pvd.tmp"));
    EXPECT_FALSE(std::filesystem::exists(vtk / "bridges.pvd.tmp"));
    EXPECT_THAT(test::TempDirectory::read(vtk / "particles.pvd"),
                HasSubstr("<VTKFile type=\"Collection\" version=\"0.1\""));

    // Every listed file exists, reads, and carries its time.
    for (const auto& [name, time] : particles) {
        auto data = readPolyData(vtk / name);
        EXPECT_EQ(data->GetNumberOfPoints(), 6) << name;
        EXPECT_EQ(timeValue(data), time) << name;
    }
    for (const auto& [name, time] : bridges) {
        EXPECT_EQ(readPolyData(vtk / name)->GetNumberOfLines(), 2) << name;
    }
    // The state at the time of each snapshot.
    auto first = readPolyData(vtk / "particles_0.vtp");
    auto second = readPolyData(vtk / "particles_1.vtp");
    const vtkIdType k7 = 4;  // ids 0 2 3 5 7 9
    EXPECT_EQ(first->GetPointData()->GetArray("id")->GetComponent(k7, 0), 7.0);
    EXPECT_EQ(first->GetPointData()->GetArray("liquid")->GetComponent(k7, 0), 8e-11);
    EXPECT_EQ(second->GetPointData()->GetArray("liquid")->GetComponent(k7, 0), 7e-11);

    const VtkWriter::Entries expected{{{0, 0.0}, {1, 0.1}, {2, 1.0 / 3.0}},
                                      {{0, 0.0}, {1, 0.1}, {2, 1.0 / 3.0}}};
    EXPECT_EQ(writer.entries(), expected);
}

TEST(VtkWriterTest, RestartRestoresTheEntriesAndDropsLaterOnes) {
    test::TempDirectory dir;
    SmallState s;
    const auto vtk = dir.path() / "VTK";
    VtkWriter::Entries checkpoint;
    {
        VtkWriter writer(vtk);
        writer.writeSnapshot(0, 0.0, s.p, s.box, s.list, referenceFilm);
        writer.writeSnapshot(1, 0.5, s.p, s.box, s.list, referenceFilm);
        checkpoint = writer.entries();
        // The run goes on past its checkpoint and is killed.
        writer.writeSnapshot(2, 1.0, s.p, s.box, s.list, referenceFilm);
    }
    VtkWriter restarted(vtk);
    restarted.setEntries(checkpoint);
    EXPECT_EQ(restarted.entries(), checkpoint);
    // setEntries writes nothing: the old list stays until the next snapshot.
    EXPECT_EQ(pvdEntries(vtk / "particles.pvd").size(), 3u);

    restarted.writeSnapshot(2, 0.9, s.p, s.box, s.list, referenceFilm);
    EXPECT_EQ(pvdEntries(vtk / "particles.pvd"),
              (std::vector<std::pair<std::string, double>>{
                  {"particles_0.vtp", 0.0}, {"particles_1.vtp", 0.5}, {"particles_2.vtp", 0.9}}));
    EXPECT_EQ(pvdEntries(vtk / "bridges.pvd").back(),
              std::make_pair(std::string("bridges_2.vtp"), 0.9));
    EXPECT_EQ(timeValue(readPolyData(vtk / "particles_2.vtp")), 0.9);
}

TEST(VtkWriterTest, BadInputThrowsAndWritesNothing) {
    test::TempDirectory dir;
    SmallState s;
    const auto vtk = dir.path() / "VTK";
    VtkWriter writer(vtk);
    EXPECT_THROW(writer.writeParticles(-1, 0.0, s.p, s.box, s.list, referenceFilm),
                 std::invalid_argument);
    EXPECT_THROW(
        writer.writeBridges(0, std::numeric_limits<double>::quiet_NaN(), s.p, s.box, s.list),
        std::invalid_argument);
    // A list built for other particles.
    s.p.add(11, Vec3(1e-3, 1e-3, 1e-3), radius, 1000.0);
    EXPECT_THROW(writer.writeParticles(0, 0.0, s.p, s.box, s.list, referenceFilm),
                 std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(vtk));

    EXPECT_THROW(writer.setEntries({{{1, 0.0}, {1, 0.1}}, {}}), std::invalid_argument);
    EXPECT_THROW(writer.setEntries({{}, {{-1, 0.0}}}), std::invalid_argument);
    EXPECT_TRUE(writer.entries().particles.empty());
}

TEST(VtkWriterTest, AFullDiskIsOneMessageWithTheReasonAndVtkPrintsNothing) {
    // The snapshot's temporary file on /dev/full, which answers writes with ENOSPC as a full
    // disk does. VTK would print its pipeline's error (with terminal colour codes) to stderr.
    test::TempDirectory dir;
    SmallState s;
    const auto vtk = dir.path() / "VTK";
    std::filesystem::create_directories(vtk);
    std::filesystem::create_symlink("/dev/full", vtk / "particles_0.vtp.tmp");
    VtkWriter writer(vtk);
    ::testing::internal::CaptureStderr();
    try {
        writer.writeParticles(0, 0.0, s.p, s.box, s.list, referenceFilm);
        ADD_FAILURE() << "no error for a full disk";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write VTK snapshot " +
                                             (vtk / "particles_0.vtp.tmp").string() +
                                             ": No space left on device");
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    EXPECT_FALSE(
        std::filesystem::exists(std::filesystem::symlink_status(vtk / "particles_0.vtp.tmp")));
    EXPECT_FALSE(std::filesystem::exists(vtk / "particles_0.vtp"));
    EXPECT_TRUE(writer.entries().particles.empty());
    // The next snapshot is written normally.
    writer.writeParticles(0, 0.0, s.p, s.box, s.list, referenceFilm);
    EXPECT_EQ(readPolyData(vtk / "particles_0.vtp")->GetNumberOfPoints(), 6);
}

TEST(VtkWriterTest, ParticlesWithoutAListHaveNoContacts) {
    test::TempDirectory dir;
    SmallState s;
    neighbour::VerletList unbuilt(0.1e-3);
    VtkWriter writer(dir.path());
    writer.writeParticles(0, 0.0, s.p, s.box, unbuilt, referenceFilm);
    auto data = readPolyData(dir.path() / "particles_0.vtp");
    vtkDataArray* contacts = data->GetPointData()->GetArray("contacts");
    ASSERT_EQ(contacts->GetNumberOfTuples(), 6);
    for (vtkIdType k = 0; k < 6; ++k) EXPECT_EQ(contacts->GetComponent(k, 0), 0.0);
}

TEST(VtkWriterTest, FieldsOfAnySourceAreSortedByIdAndOnlyTheGivenOnesWritten) {
    test::TempDirectory dir;
    VtkWriter writer(dir.path());
    const std::vector<std::int64_t> id{7, 3};
    const std::vector<Vec3> x{Vec3(1, 2, 3), Vec3(4, 5, 6)};
    const std::vector<double> r{0.5, 0.25}, liquid{2e-12, 1e-12};
    const std::vector<int> bridges{1, 0};
    VtkWriter::ParticleFields f;
    f.id = id;
    f.position = x;
    f.radius = r;
    f.liquid = liquid;
    f.bridges = bridges;
    writer.writeParticles(3, 0.5, f);
    auto data = readPolyData(dir.path() / "particles_3.vtp");
    EXPECT_EQ(arrayNames(data->GetPointData()),
              (std::set<std::string>{"id", "radius", "liquid", "bridges"}));
    ASSERT_EQ(data->GetNumberOfPoints(), 2);
    // id 3 first.
    EXPECT_EQ(data->GetPointData()->GetArray("id")->GetComponent(0, 0), 3.0);
    EXPECT_EQ(data->GetPoint(0)[0], 4.0);
    EXPECT_EQ(data->GetPointData()->GetArray("liquid")->GetComponent(0, 0), 1e-12);
    EXPECT_EQ(data->GetPointData()->GetArray("bridges")->GetComponent(1, 0), 1.0);
    EXPECT_EQ(timeValue(data), 0.5);

    const std::vector<double> wrongSize{1.0};
    f.temperature = wrongSize;
    EXPECT_THROW(writer.writeParticles(4, 0.5, f), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "particles_4.vtp"));
}

TEST(VtkWriterTest, BridgeLinesOfAnySourceAreSortedByTheirIds) {
    test::TempDirectory dir;
    VtkWriter writer(dir.path());
    writer.writeBridges(
        1, 0.0,
        {{5, 9, Vec3(0, 0, 0), Vec3(1, 0, 0), 2e-12}, {1, 2, Vec3(0, 1, 0), Vec3(0, 2, 0), 1e-12}});
    auto data = readPolyData(dir.path() / "bridges_1.vtp");
    ASSERT_EQ(data->GetNumberOfCells(), 2);
    EXPECT_EQ(data->GetCellData()->GetArray("bridgeVolume")->GetComponent(0, 0), 1e-12);
    EXPECT_EQ(data->GetCellData()->GetArray("ids")->GetComponent(1, 1), 9.0);
    EXPECT_EQ(data->GetPoint(1)[1], 2.0);
}

TEST(VtkWriterPvdCollectionTest, AddReplacesTheTimeOfAnIndexAndKeepsIndexOrder) {
    test::TempDirectory dir;
    PvdCollection pvd(dir.path() / "a" / "x.pvd", "x");
    EXPECT_EQ(pvd.dataFileName(12), "x_12.vtp");
    pvd.add(3, 0.3);
    pvd.add(1, 0.1);
    pvd.add(3, 0.35);
    EXPECT_EQ(pvd.entries(), (std::vector<PvdCollection::Entry>{{1, 0.1}, {3, 0.35}}));
    EXPECT_EQ(pvdEntries(dir.path() / "a" / "x.pvd"),
              (std::vector<std::pair<std::string, double>>{{"x_1.vtp", 0.1}, {"x_3.vtp", 0.35}}));
    EXPECT_THROW(pvd.add(4, std::numeric_limits<double>::infinity()), std::invalid_argument);
    EXPECT_EQ(pvd.entries().size(), 2u);
}

}  // namespace
}  // namespace pendular::io
