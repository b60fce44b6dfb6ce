// ParaView snapshots of a run: particles and liquid bridges as VTK XML poly data with .pvd lists.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "io/PvdCollection.hpp"
#include "neighbour/VerletList.hpp"

namespace pendular::io {

/// Writes ParaView snapshots into one directory (a case's VTK/, like LIGGGHTS dumps or
/// foamToVTK):
///
/// - particles_<index>.vtp: one vertex cell per particle at its position [m], sorted by id
///   (the in-memory order changes with spatial sorting, so files are comparable between
///   steps), with point data
///     id (Int64), radius [m], velocity [m/s] (3), fluctuatingVelocity v − u(y) e_x [m/s] (3;
///     u(y) = γ (y − H/2), docs/physics.md §2), angularVelocity [rad/s] (3), liquid (film L_i, m³),
///     liquidRelative (L_i / L_p,0; 0 when L_p,0 = 0), liquidWithBridges (L_i plus the shares
///     of its bridges: a bridge of volume V_b with ratio n gives n V_b to the lower-index
///     particle i of its list pair and (1 − n) V_b to j, as at rupture, Eq. 16), temperature
///     (θ_i), contacts (number of pairs touched at the last force evaluation, Int32) and
///     bridges (number of pairs with a bridge holding liquid, V_b > 0, Int32);
/// - bridges_<index>.vtp: one line cell per liquid bridge (hasBridge and V_b > 0), from the
///   particle a of smaller id to a's side of the other particle b, x_a − r_ab with r_ab the
///   minimum Lees–Edwards image of x_a − x_b, so bridges across the periodic boundaries are
///   drawn short; cell data bridgeVolume (V_b, m³) and ids (Int64, 2 components: id_a, id_b).
///   Lines are sorted by (id_a, id_b).
/// - particles.pvd and bridges.pvd: the collections (PvdCollection), rewritten after each
///   snapshot, so ParaView opens one file and plays the run in simulation time.
///
/// Every .vtp is binary, appended (raw, UInt64 headers) and zlib-compressed, carries its time in
/// the field data array TimeValue, and is written to "<file>.tmp" first and then renamed, so
/// neither a snapshot nor a collection is ever seen half written. Nothing is written before the
/// first snapshot; the directory is created then. The collections are kept in memory (the
/// directory is never scanned): a restarted run restores them with setEntries().
///
/// The Verlet list must be built for the current particle order (as it is after every step).
class VtkWriter {
public:
    /// The particle fields of one snapshot, from any source (a run, or another code's dump:
    /// utilities/lammpsToVTK), one entry per particle in any order. id, position and radius are
    /// required; every other field is written only when given (size n), with the names above.
    struct ParticleFields {
        std::span<const std::int64_t> id;
        std::span<const Vec3> position;
        std::span<const double> radius;
        std::span<const Vec3> velocity, fluctuatingVelocity, angularVelocity;
        std::span<const double> liquid, liquidRelative, liquidWithBridges, temperature;
        std::span<const int> contacts, bridges;
    };
    /// One bridge line: particle ids (a < b), its two ends [m] and V_b [m³].
    struct BridgeLine {
        std::int64_t a, b;
        Vec3 from, to;
        double volume;
    };

    /// The snapshot lists of both collections, for checkpoints.
    struct Entries {
        std::vector<PvdCollection::Entry> particles;
        std::vector<PvdCollection::Entry> bridges;
        bool operator==(const Entries&) const = default;
    };

    /// directory: where the files go, e.g. <case>/VTK. Writes nothing.
    explicit VtkWriter(std::filesystem::path directory);

    /// Writes particles_<index>.vtp and rewrites particles.pvd. referenceFilm is L_p,0 [m³].
    /// Throws std::invalid_argument for a negative index, a non-finite time or a Verlet list
    /// that does not match the particles, std::runtime_error when a file cannot be written.
    void writeParticles(int index, double time, const core::Particles& particles,
                        const core::LeesEdwardsBox& box, const neighbour::VerletList& list,
                        double referenceFilm);

    /// The same from fields of any source (sorted by id here). Throws std::invalid_argument
    /// for a field of the wrong size, and as writeParticles() above.
    void writeParticles(int index, double time, const ParticleFields& fields);

    /// Writes bridges_<index>.vtp and rewrites bridges.pvd (errors as writeParticles()).
    void writeBridges(int index, double time, const core::Particles& particles,
                      const core::LeesEdwardsBox& box, const neighbour::VerletList& list);

    /// The same from lines of any source (sorted by (a, b) here).
    void writeBridges(int index, double time, std::vector<BridgeLine> lines);

    /// writeParticles() and writeBridges() with the same index and time.
    void writeSnapshot(int index, double time, const core::Particles& particles,
                       const core::LeesEdwardsBox& box, const neighbour::VerletList& list,
                       double referenceFilm);

    /// The (index, time) lists written so far (or restored), sorted by index.
    Entries entries() const;
    /// Restores the lists, e.g. from a checkpoint; writes nothing (the next snapshot rewrites
    /// both .pvd files). Throws std::invalid_argument as PvdCollection::setEntries().
    void setEntries(const Entries& entries);

    const std::filesystem::path& directory() const { return directory_; }

private:
    std::filesystem::path directory_;
    PvdCollection particles_;
    PvdCollection bridges_;
};

}  // namespace pendular::io
