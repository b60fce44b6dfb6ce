// ParaView snapshots of a run: particles and liquid bridges as VTK XML poly data with .pvd lists.
#include "io/VtkWriter.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataCompressor.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "io/AtomicFile.hpp"
#include "io/VtkErrorScope.hpp"

namespace pendular::io {

namespace {

void checkSnapshot(int index, double time, const std::filesystem::path& directory) {
    if (index < 0) {
        throw std::invalid_argument("VTK snapshot in " + directory.string() + ": index " +
                                    std::to_string(index) + " is negative");
    }
    if (!std::isfinite(time)) {
        throw std::invalid_argument("VTK snapshot " + std::to_string(index) + " in " +
                                    directory.string() + ": time is not finite");
    }
}

// The list's rows must be the current particles (it is rebuilt after reordering).
void checkList(const core::Particles& p, const neighbour::VerletList& list) {
    if (list.empty()) return;
    if (list.offsets().size() != p.size() + 1) {
        throw std::invalid_argument(
            "VTK snapshot: the Verlet list has " + std::to_string(list.offsets().size() - 1) +
            " rows but there are " + std::to_string(p.size()) + " particles");
    }
    for (const std::uint32_t j : list.neighbours()) {
        if (j >= p.size()) {
            throw std::invalid_argument("VTK snapshot: the Verlet list names particle index " +
                                        std::to_string(j) + " of " + std::to_string(p.size()));
        }
    }
}

// Calls f(i, j, history) for every listed pair.
template <class F>
void forEachPair(const neighbour::VerletList& list, F&& f) {
    if (list.empty()) return;
    const auto offsets = list.offsets();
    const auto neighbours = list.neighbours();
    const auto history = list.history();
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) f(i, neighbours[k], history[k]);
    }
}

bool holdsLiquid(const neighbour::PairHistory& h) { return h.hasBridge && h.bridgeVolume > 0.0; }

vtkNew<vtkDoubleArray> doubleArray(const char* name, int components, vtkIdType tuples) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(tuples);
    return a;
}

void setTime(vtkPolyData* data, double time) {
    vtkNew<vtkDoubleArray> t;
    t->SetName("TimeValue");
    t->SetNumberOfTuples(1);
    t->SetValue(0, time);
    data->GetFieldData()->AddArray(t);
}

// Binary, appended (raw), zlib-compressed, written atomically (AtomicFile). VTK's own messages
// are collected, not printed (VtkErrorScope); a failure is one exception naming the file and
// the reason: VTK's error code carries errno for failed system calls.
void writePolyData(vtkPolyData* data, const std::filesystem::path& file) {
    AtomicFile::replace(file, [data](const std::filesystem::path& tmp) {
        vtkNew<vtkXMLPolyDataWriter> writer;
        VtkErrorScope vtkErrors;
        vtkErrors.watch(writer);
        vtkErrors.watch(writer->GetExecutive());
        writer->SetInputData(data);
        writer->SetFileName(tmp.c_str());
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        writer->SetCompressorTypeToZLib();
        vtkErrors.watch(writer->GetCompressor());
        writer->SetHeaderTypeToUInt64();
        const int written = writer->Write();
        if (const unsigned long code = writer->GetErrorCode(); written != 1 || code != 0) {
            // Codes below vtkErrorCode::FirstVTKErrorCode are errno values ("No space left on
            // device"); without a code, VTK's own first message is the best reason there is.
            // VTK's own OutOfDiskSpaceError (its stream check, not a failed system call) is the
            // system's ENOSPC: said in the system's words, as the other writers say it.
            std::string reason = code == vtkErrorCode::OutOfDiskSpaceError ? std::strerror(ENOSPC)
                                 : code != 0 ? vtkErrorCode::GetStringFromErrorCode(code)
                                             : "VTK: " + vtkErrors.firstMessage();
            if (reason == "VTK: ") reason = "VTK gives no reason";
            throw std::runtime_error("cannot write VTK snapshot " + tmp.string() + ": " + reason);
        }
    });
}

}  // namespace

VtkWriter::VtkWriter(std::filesystem::path directory)
    : directory_(std::move(directory)),
      particles_(directory_ / "particles.pvd", "particles"),
      bridges_(directory_ / "bridges.pvd", "bridges") {}

void VtkWriter::writeParticles(int index, double time, const core::Particles& p,
                               const core::LeesEdwardsBox& box, const neighbour::VerletList& list,
                               double referenceFilm) {
    checkSnapshot(index, time, directory_);
    checkList(p, list);
    const std::size_t n = p.size();

    // Per-pair counts and bridge shares, by particle index.
    std::vector<int> contacts(n, 0), bridges(n, 0);
    std::vector<double> withBridges(p.liquid().begin(), p.liquid().end());
    forEachPair(list, [&](std::size_t i, std::size_t j, const neighbour::PairHistory& h) {
        if (h.touched) {
            ++contacts[i];
            ++contacts[j];
        }
        if (holdsLiquid(h)) {
            ++bridges[i];
            ++bridges[j];
            withBridges[i] += h.bridgeRatio * h.bridgeVolume;
            withBridges[j] += (1.0 - h.bridgeRatio) * h.bridgeVolume;
        }
    });
    std::vector<Vec3> fluctuating(n);
    std::vector<double> relative(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& x = p.position()[i];
        const Vec3& v = p.velocity()[i];
        fluctuating[i] = Vec3(v.x() - box.meanVelocity(x.y()), v.y(), v.z());
        relative[i] = referenceFilm > 0.0 ? p.liquid()[i] / referenceFilm : 0.0;
    }
    ParticleFields fields;
    fields.id = p.id();
    fields.position = p.position();
    fields.radius = p.radius();
    fields.velocity = p.velocity();
    fields.fluctuatingVelocity = fluctuating;
    fields.angularVelocity = p.angularVelocity();
    fields.liquid = p.liquid();
    fields.liquidRelative = relative;
    fields.liquidWithBridges = withBridges;
    fields.temperature = p.temperature();
    fields.contacts = contacts;
    fields.bridges = bridges;
    writeParticles(index, time, fields);
}

void VtkWriter::writeParticles(int index, double time, const ParticleFields& f) {
    checkSnapshot(index, time, directory_);
    const std::size_t n = f.id.size();
    const auto check = [&](std::size_t size, const char* name, bool required) {
        if ((required || size != 0) && size != n) {
            throw std::invalid_argument("VTK snapshot " + std::to_string(index) + ": field " +
                                        name + " has " + std::to_string(size) + " entries for " +
                                        std::to_string(n) + " particles");
        }
    };
    check(f.position.size(), "position", true);
    check(f.radius.size(), "radius", true);
    check(f.velocity.size(), "velocity", false);
    check(f.fluctuatingVelocity.size(), "fluctuatingVelocity", false);
    check(f.angularVelocity.size(), "angularVelocity", false);
    check(f.liquid.size(), "liquid", false);
    check(f.liquidRelative.size(), "liquidRelative", false);
    check(f.liquidWithBridges.size(), "liquidWithBridges", false);
    check(f.temperature.size(), "temperature", false);
    check(f.contacts.size(), "contacts", false);
    check(f.bridges.size(), "bridges", false);

    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return f.id[a] < f.id[b]; });

    const auto tuples = static_cast<vtkIdType>(n);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(tuples);
    vtkNew<vtkCellArray> vertices;
    vtkNew<vtkTypeInt64Array> ids;
    ids->SetName("id");
    ids->SetNumberOfTuples(tuples);
    for (vtkIdType k = 0; k < tuples; ++k) {
        const std::size_t i = order[static_cast<std::size_t>(k)];
        const Vec3& x = f.position[i];
        points->SetPoint(k, x.x(), x.y(), x.z());
        vertices->InsertNextCell(1, &k);
        ids->SetValue(k, f.id[i]);
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetVerts(vertices);
    auto* pd = data->GetPointData();
    pd->AddArray(ids);
    // Each given field in id order, in the order of the class comment.
    const auto scalars = [&](const char* name, std::span<const double> values) {
        if (values.empty()) return;
        auto a = doubleArray(name, 1, tuples);
        for (vtkIdType k = 0; k < tuples; ++k)
            a->SetValue(k, values[order[static_cast<std::size_t>(k)]]);
        pd->AddArray(a);
    };
    const auto vectors = [&](const char* name, std::span<const Vec3> values) {
        if (values.empty()) return;
        auto a = doubleArray(name, 3, tuples);
        for (vtkIdType k = 0; k < tuples; ++k) {
            const Vec3& v = values[order[static_cast<std::size_t>(k)]];
            a->SetTuple3(k, v.x(), v.y(), v.z());
        }
        pd->AddArray(a);
    };
    const auto counts = [&](const char* name, std::span<const int> values) {
        if (values.empty()) return;
        vtkNew<vtkIntArray> a;
        a->SetName(name);
        a->SetNumberOfTuples(tuples);
        for (vtkIdType k = 0; k < tuples; ++k)
            a->SetValue(k, values[order[static_cast<std::size_t>(k)]]);
        pd->AddArray(a);
    };
    scalars("radius", f.radius);
    vectors("velocity", f.velocity);
    vectors("fluctuatingVelocity", f.fluctuatingVelocity);
    vectors("angularVelocity", f.angularVelocity);
    scalars("liquid", f.liquid);
    scalars("liquidRelative", f.liquidRelative);
    scalars("liquidWithBridges", f.liquidWithBridges);
    scalars("temperature", f.temperature);
    counts("contacts", f.contacts);
    counts("bridges", f.bridges);
    setTime(data, time);

    writePolyData(data, directory_ / particles_.dataFileName(index));
    particles_.add(index, time);
}

void VtkWriter::writeBridges(int index, double time, const core::Particles& p,
                             const core::LeesEdwardsBox& box, const neighbour::VerletList& list) {
    checkSnapshot(index, time, directory_);
    checkList(p, list);
    const auto& id = p.id();
    const auto& x = p.position();
    std::vector<BridgeLine> lines;
    forEachPair(list, [&](std::size_t i, std::size_t j, const neighbour::PairHistory& h) {
        if (!holdsLiquid(h)) return;
        if (id[j] < id[i]) std::swap(i, j);
        // From the particle a of smaller id to a's side of b (minimum image).
        Vec3 r = x[i] - x[j];
        box.minimumImage(r);
        lines.push_back({id[i], id[j], x[i], x[i] - r, h.bridgeVolume});
    });
    writeBridges(index, time, std::move(lines));
}

void VtkWriter::writeBridges(int index, double time, std::vector<BridgeLine> found) {
    checkSnapshot(index, time, directory_);
    std::sort(found.begin(), found.end(), [](const BridgeLine& l, const BridgeLine& r) {
        return std::pair(l.a, l.b) < std::pair(r.a, r.b);
    });

    const auto lines = static_cast<vtkIdType>(found.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(2 * lines);
    vtkNew<vtkCellArray> cells;
    auto volume = doubleArray("bridgeVolume", 1, lines);
    vtkNew<vtkTypeInt64Array> ids;
    ids->SetName("ids");
    ids->SetNumberOfComponents(2);
    ids->SetNumberOfTuples(lines);
    for (vtkIdType c = 0; c < lines; ++c) {
        const BridgeLine& bridge = found[static_cast<std::size_t>(c)];
        points->SetPoint(2 * c, bridge.from.x(), bridge.from.y(), bridge.from.z());
        points->SetPoint(2 * c + 1, bridge.to.x(), bridge.to.y(), bridge.to.z());
        const std::array<vtkIdType, 2> ends{2 * c, 2 * c + 1};
        cells->InsertNextCell(2, ends.data());
        volume->SetValue(c, bridge.volume);
        ids->SetTypedComponent(c, 0, bridge.a);
        ids->SetTypedComponent(c, 1, bridge.b);
    }

    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(cells);
    data->GetCellData()->AddArray(volume);
    data->GetCellData()->AddArray(ids);
    setTime(data, time);

    writePolyData(data, directory_ / bridges_.dataFileName(index));
    bridges_.add(index, time);
}

void VtkWriter::writeSnapshot(int index, double time, const core::Particles& p,
                              const core::LeesEdwardsBox& box, const neighbour::VerletList& list,
                              double referenceFilm) {
    writeParticles(index, time, p, box, list, referenceFilm);
    writeBridges(index, time, p, box, list);
}

VtkWriter::Entries VtkWriter::entries() const {
    return Entries{particles_.entries(), bridges_.entries()};
}

void VtkWriter::setEntries(const Entries& entries) {
    // Validate both before changing either.
    PvdCollection particles = particles_, bridges = bridges_;
    particles.setEntries(entries.particles);
    bridges.setEntries(entries.bridges);
    particles_ = std::move(particles);
    bridges_ = std::move(bridges);
}

}  // namespace pendular::io
