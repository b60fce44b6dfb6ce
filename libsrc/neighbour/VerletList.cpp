// Half Verlet list built from linked cells, with a Lees–Edwards-aware rebuild test.
#include "neighbour/VerletList.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace pendular::neighbour {

namespace {
constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

int cellOf(double x, double cellSize, int n) {
    int c = static_cast<int>(std::floor(x / cellSize));
    return std::clamp(c, 0, n - 1);
}

// Cell index modulo n for the few cells outside [0, n) a stencil reaches (no integer division:
// two of them per cell visited made the modulo the largest cost of a build).
int wrapIndex(int c, int n) {
    while (c < 0) c += n;
    while (c >= n) c -= n;
    return c;
}

// The history of pair (i, j) is stored as seen from i, its particle of smaller index: u_t
// accumulates the slip of i relative to j, n_i and Q_i belong to i. When reordering puts the
// two particles the other way round, the same physical state seen from the new first particle
// is u_t → −u_t, n → 1 − n, Q_i ↔ Q_j.
PairHistory seenFromOtherSide(const PairHistory& h) {
    PairHistory r = h;
    r.springT = -h.springT;
    r.bridgeRatio = 1.0 - h.bridgeRatio;
    r.rateI = h.rateJ;
    r.rateJ = h.rateI;
    return r;
}

/// v resized to n elements, its storage kept from call to call (so that its pages stay mapped)
/// but within a margin of n: a buffer that grew at doubling steps or for a denser state would
/// otherwise keep up to twice the memory the list needs.
template <class T>
void resizeKeeping(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n || v.capacity() > n + n / 4 + 1024) {
        std::vector<T>().swap(v);  // free before allocating: a lower peak
        v.reserve(n + n / 64);
    }
    v.resize(n);
}

/// First row of block t of nthreads equal blocks of n rows.
std::size_t blockStart(std::size_t n, int t, int nthreads) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nthreads);
}

/// Particles binned into nc³ cubic cells of edge cs by counting sort; cell index
/// (cy * nc + cz) * nc + cx, members of a cell in index order.
struct LinkedCells {
    int nc = 0;
    double cs = 0.0;
    std::vector<std::uint32_t> start, members;

    LinkedCells(const std::vector<Vec3>& x, int cellsPerSide, double length)
        : nc(cellsPerSide), cs(length / cellsPerSide) {
        const std::size_t n = x.size();
        const std::size_t ncell = static_cast<std::size_t>(nc) * nc * nc;
        start.assign(ncell + 1, 0);
        members.resize(n);
        std::vector<std::uint32_t> cellOfParticle(n);
        for (std::size_t i = 0; i < n; ++i) {
            cellOfParticle[i] = static_cast<std::uint32_t>(
                (cellOf(x[i].y(), cs, nc) * nc + cellOf(x[i].z(), cs, nc)) * nc +
                cellOf(x[i].x(), cs, nc));
            ++start[cellOfParticle[i] + 1];
        }
        for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            members[fill[cellOfParticle[i]]++] = static_cast<std::uint32_t>(i);
    }
};
}  // namespace

VerletList::VerletList(double skin) : skin_(skin) {
    if (!(skin > 0.0)) throw std::invalid_argument("VerletList: skin must be positive");
}

// The steps of a build, in order: (1) keep the histories that carry state in a compact copy;
// (2) bin the particles into linked cells; (3) collect the new rows; (4) give them their
// histories by particle id; (5) keep the pairs that hold a liquid bridge however far apart;
// (6) record what the rebuild test compares with.
void VerletList::build(const core::Particles& p, const core::LeesEdwardsBox& box, double time,
                       double range) {
    const std::size_t n = p.size();
    if (n >= none) throw std::invalid_argument("VerletList: too many particles");
    const int nthreads = std::max(1, std::min<int>(threads_, static_cast<int>(n / 64) + 1));
    const std::size_t oldN = offsets_.empty() ? 0 : offsets_.size() - 1;
    const std::size_t pairsBefore = neighbours_.size();

    carryStatefulHistories(oldN);
    neighbours_.clear();
    history_.clear();
    // The row index is released for the build and made anew at its end, like the smaller
    // working arrays below (held between builds they raised the peak of a random packing,
    // which relaxes between its builds, above 1 KiB per particle at 10^5).
    std::vector<std::uint32_t>().swap(rows_);
    std::vector<std::uint8_t> matched(carry_.neighbours.size(), 0);

    // Old index of each particle; the same index when the order did not change.
    const bool sameOrder = ids_.size() == n && std::equal(ids_.begin(), ids_.end(), p.id().begin());
    const std::vector<std::uint32_t> oldOfNew =
        sameOrder || carry_.neighbours.empty() ? std::vector<std::uint32_t>{} : oldIndexOfNew(p);

    // Room for the rows: the pairs per particle of the last build and a margin.
    const double perParticle =
        oldN > 0 ? 1.1 * static_cast<double>(pairsBefore) / static_cast<double>(oldN) + 1.0 : 8.0;
    std::vector<Vec3>().swap(x0_);  // rewritten at the end; not needed meanwhile
    auto blockRows = collectRows(p, box, range, nthreads, perParticle);
    matchHistories(blockRows, n, nthreads, sameOrder, oldOfNew, matched);
    keepBridgedPairs(p, matched);
    recordBuild(p, time, range, nthreads);
}

void VerletList::carryStatefulHistories(std::size_t oldN) {
    // Rows by old index (j ascending); the list's arrays then take the new rows, so a build
    // needs about one list plus the contacts. The arrays and the copy keep their storage from
    // build to build (within a margin, resizeKeeping): allocated anew, every page faulted in
    // again at every build, three quarters of the build time on a virtual machine
    // (docs/performance.md, "Memory").
    auto& carryOff = carry_.offsets;
    auto& carryNb = carry_.neighbours;
    auto& carryHist = carry_.history;
    carryOff.clear();
    carryNb.clear();
    carryHist.clear();
    if (oldN == 0) return;
    // Count per old row, then copy; both over blocks of rows in parallel.
    carryOff.assign(oldN + 1, 0);
    const int ct = std::max(1, std::min<int>(threads_, static_cast<int>(oldN / 64) + 1));
#pragma omp parallel num_threads(ct) if (ct > 1)
    {
#pragma omp for schedule(static)
        for (std::size_t oi = 0; oi < oldN; ++oi) {
            std::uint32_t c = 0;
            for (std::uint32_t k = offsets_[oi]; k < offsets_[oi + 1]; ++k)
                c += history_[k].carriesState() ? 1 : 0;
            carryOff[oi + 1] = c;
        }
#pragma omp single
        {
            for (std::size_t oi = 0; oi < oldN; ++oi) carryOff[oi + 1] += carryOff[oi];
            resizeKeeping(carryNb, carryOff[oldN]);
            resizeKeeping(carryHist, carryOff[oldN]);
        }
#pragma omp for schedule(static)
        for (std::size_t oi = 0; oi < oldN; ++oi) {
            std::uint32_t c = carryOff[oi];
            for (std::uint32_t k = offsets_[oi]; k < offsets_[oi + 1]; ++k)
                if (history_[k].carriesState()) {
                    carryNb[c] = neighbours_[k];
                    carryHist[c] = history_[k];
                    ++c;
                }
        }
    }
}

std::vector<std::uint32_t> VerletList::oldIndexOfNew(const core::Particles& p) const {
    const auto& id = p.id();
    std::int64_t maxId = -1;
    for (auto a : ids_) maxId = std::max(maxId, a);
    std::vector<std::uint32_t> oldIndex(static_cast<std::size_t>(maxId + 1), none);
    for (std::size_t k = 0; k < ids_.size(); ++k)
        oldIndex[static_cast<std::size_t>(ids_[k])] = static_cast<std::uint32_t>(k);
    std::vector<std::uint32_t> oldOfNew(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        oldOfNew[i] = id[i] <= maxId ? oldIndex[static_cast<std::size_t>(id[i])] : none;
    return oldOfNew;
}

namespace {
/// What the candidate search of a row needs (step 3 of a build).
struct RowSearch {
    const std::vector<Vec3>& x;
    const std::vector<double>& r;
    const core::LeesEdwardsBox& box;
    double range, skin, rcMax;
    const LinkedCells* cells;  // null: every j > i is a candidate (a box under 3 cells wide)
};

/// Writes the candidates of row i from out[pos] on and returns the cursor past the listed ones:
/// j > i within r_i + r_j + range + skin, j ascending.
std::size_t searchRow(const RowSearch& s, std::size_t i, std::vector<std::uint32_t>& out,
                      std::size_t pos) {
    const std::size_t begin = pos;
    const Vec3 xi = s.x[i];
    const double ri = s.r[i] + s.range + s.skin;
    // Every candidate is tested and written; the cursor advances only for a listed pair
    // (j > i and within reach): no branch on either test, which are unpredictable.
    auto consider = [&](std::uint32_t j) {
        const double rc = ri + s.r[j];
        out[pos] = j;
        pos += (j > i) & (s.box.squaredDistance(xi, s.x[j]) < rc * rc) ? 1 : 0;
    };
    auto room = [&](std::size_t count) {
        if (out.size() < pos + count) out.resize(2 * (pos + count));
    };
    if (s.cells == nullptr) {
        const std::size_t n = s.x.size();
        room(n - i);
        for (std::size_t j = i + 1; j < n; ++j) consider(static_cast<std::uint32_t>(j));
        return pos;
    }
    const LinkedCells& cells = *s.cells;
    const int nc = cells.nc;
    const double cs = cells.cs;
    const int cx = cellOf(xi.x(), cs, nc), cy = cellOf(xi.y(), cs, nc), cz = cellOf(xi.z(), cs, nc);
    for (int dy = -1; dy <= 1; ++dy) {
        const int ny = cy + dy;
        // Rows across the y boundary are displaced by the Lees–Edwards offset: the image above
        // sits at x + Δ, the image below at x − Δ. Search the x cells around x_i ∓ Δ.
        int xlo = cx - 1, xhi = cx + 1;
        if (ny >= nc || ny < 0) {
            const double xc = xi.x() + (ny >= nc ? -s.box.offset() : s.box.offset());
            xlo = static_cast<int>(std::floor((xc - s.rcMax) / cs));
            xhi = static_cast<int>(std::floor((xc + s.rcMax) / cs));
            if (xhi - xlo + 1 > nc) xhi = xlo + nc - 1;
        }
        const int wy = wrapIndex(ny, nc);
        for (int dz = -1; dz <= 1; ++dz) {
            const int wz = wrapIndex(cz + dz, nc);
            for (int kx = xlo; kx <= xhi; ++kx) {
                const int wx = wrapIndex(kx, nc);
                const std::size_t c = static_cast<std::size_t>((wy * nc + wz) * nc + wx);
                const std::uint32_t m0 = cells.start[c], m1 = cells.start[c + 1];
                // Members are in index order, and particles are nearly in cell order (sorted
                // every few builds): most cells lie wholly below i (nothing to test) or wholly
                // above.
                if (m0 == m1 || cells.members[m1 - 1] <= i) continue;
                room(m1 - m0);
                for (std::uint32_t m = m0; m < m1; ++m) consider(cells.members[m]);
            }
        }
    }
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(begin),
              out.begin() + static_cast<std::ptrdiff_t>(pos));
    return pos;
}
}  // namespace

std::vector<std::vector<std::uint32_t>> VerletList::collectRows(const core::Particles& p,
                                                                const core::LeesEdwardsBox& box,
                                                                double range, int nthreads,
                                                                double perParticle) {
    const std::size_t n = p.size();
    // 2. Linked cells at least r_cut wide; no more cells than about 2 per particle (a huge,
    //    sparse box would otherwise allocate a cell array far larger than the particles).
    const double h = box.length();
    const double rcMax = 2.0 * p.maxRadius() + range + skin_;
    const int ncMax = std::max(3, static_cast<int>(std::cbrt(2.0 * static_cast<double>(n))));
    const int nc = std::min(ncMax, static_cast<int>(std::floor(h / rcMax)));
    const bool useCells = nc >= 3;
    const LinkedCells cells = useCells ? LinkedCells(p.position(), nc, h) : LinkedCells({}, 1, h);
    const RowSearch search{
        p.position(), p.radius(), box, range, skin_, rcMax, useCells ? &cells : nullptr};

    // 3. Each thread collects a block of rows; offsets_ gets the row starts (the blocks are
    //    concatenated in row order by matchHistories).
    offsets_.assign(n + 1, 0);
    std::vector<std::vector<std::uint32_t>> blockRows(static_cast<std::size_t>(nthreads));
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
    {
        const int t = omp_get_thread_num();
        const std::size_t i0 = blockStart(n, t, nthreads), i1 = blockStart(n, t + 1, nthreads);
        auto& out = blockRows[static_cast<std::size_t>(t)];
        out.resize(static_cast<std::size_t>(perParticle * static_cast<double>(i1 - i0)) + 64);
        std::size_t pos = 0;
        for (std::size_t i = i0; i < i1; ++i) {
            const std::size_t begin = pos;
            pos = searchRow(search, i, out, pos);
            offsets_[i + 1] = static_cast<std::uint32_t>(pos - begin);
        }
        out.resize(pos);
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (static_cast<std::uint64_t>(offsets_[i]) + offsets_[i + 1] >= none)
            throw std::length_error("VerletList: more than 2^32 pairs");
        offsets_[i + 1] += offsets_[i];
    }
    resizeKeeping(neighbours_, offsets_[n]);
    resizeKeeping(history_, offsets_[n]);
    return blockRows;
}

void VerletList::matchHistories(std::vector<std::vector<std::uint32_t>>& blockRows, std::size_t n,
                                int nthreads, bool sameOrder,
                                const std::vector<std::uint32_t>& oldOfNew,
                                std::vector<std::uint8_t>& matched) {
    // 4. Each thread copies its block of rows into the list and finds their histories in the
    //    compact copy by particle id; the rest of the new rows keep default histories.
    const auto& carryOff = carry_.offsets;
    const auto& carryNb = carry_.neighbours;
    const auto& carryHist = carry_.history;
    const std::span<const std::uint32_t> nb = neighbours_;
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
    {
        const int t = omp_get_thread_num();
        const std::size_t i0 = blockStart(n, t, nthreads), i1 = blockStart(n, t + 1, nthreads);
        auto& rows = blockRows[static_cast<std::size_t>(t)];
        std::copy(rows.begin(), rows.end(), neighbours_.begin() + offsets_[i0]);
        std::vector<std::uint32_t>().swap(rows);
        for (std::size_t i = i0; i < i1; ++i) {
            if (carryNb.empty()) continue;
            const std::uint32_t oi = sameOrder ? static_cast<std::uint32_t>(i) : oldOfNew[i];
            if (oi == none) continue;
            for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
                const std::uint32_t oj = sameOrder ? nb[k] : oldOfNew[nb[k]];
                if (oj == none) continue;
                // The old pair is stored in the row of its lower old index.
                const std::uint32_t lo = std::min(oi, oj), hi = std::max(oi, oj);
                for (std::uint32_t c = carryOff[lo]; c < carryOff[lo + 1]; ++c) {
                    if (carryNb[c] == hi) {
                        // i < j: the old orientation holds when oi < oj.
                        history_[k] = oi < oj ? carryHist[c] : seenFromOtherSide(carryHist[c]);
                        matched[c] = 1;
                        break;
                    }
                }
            }
        }
    }
}

void VerletList::keepBridgedPairs(const core::Particles& p,
                                  const std::vector<std::uint8_t>& matched) {
    // 5. A carried pair holding a liquid bridge that the search did not list is merged into its
    //    row (j ascending), however far apart.
    const std::size_t n = p.size();
    const std::size_t oldN = carry_.offsets.empty() ? 0 : carry_.offsets.size() - 1;
    const auto& carryOff = carry_.offsets;
    const auto& carryNb = carry_.neighbours;
    const auto& carryHist = carry_.history;
    std::vector<std::tuple<std::uint32_t, std::uint32_t, PairHistory>> extra;
    std::vector<std::size_t> newIndex;
    for (std::size_t oi = 0; oi < oldN; ++oi) {
        for (std::uint32_t c = carryOff[oi]; c < carryOff[oi + 1]; ++c) {
            if (matched[c] || !carryHist[c].hasBridge) continue;
            if (newIndex.empty()) newIndex = p.indexOfId();
            const auto a = static_cast<std::size_t>(ids_[oi]);
            const auto b = static_cast<std::size_t>(ids_[carryNb[c]]);
            if (a >= newIndex.size() || b >= newIndex.size()) continue;
            const std::size_t i = newIndex[a], j = newIndex[b];
            if (i >= n || j >= n) continue;
            extra.emplace_back(static_cast<std::uint32_t>(std::min(i, j)),
                               static_cast<std::uint32_t>(std::max(i, j)),
                               i < j ? carryHist[c] : seenFromOtherSide(carryHist[c]));
        }
    }
    if (extra.empty()) return;
    std::sort(extra.begin(), extra.end(), [](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
    });
    std::vector<std::uint32_t> off2(n + 1, 0), nb2;
    std::vector<PairHistory> h2;
    nb2.reserve(neighbours_.size() + extra.size());
    h2.reserve(neighbours_.size() + extra.size());
    std::size_t e = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t k = offsets_[i];
        while (k < offsets_[i + 1] || (e < extra.size() && std::get<0>(extra[e]) == i)) {
            const bool takeExtra = e < extra.size() && std::get<0>(extra[e]) == i &&
                                   (k == offsets_[i + 1] || std::get<1>(extra[e]) < neighbours_[k]);
            if (takeExtra) {
                nb2.push_back(std::get<1>(extra[e]));
                h2.push_back(std::get<2>(extra[e]));
                ++e;
            } else {
                nb2.push_back(neighbours_[k]);
                h2.push_back(history_[k]);
                ++k;
            }
        }
        off2[i + 1] = static_cast<std::uint32_t>(nb2.size());
    }
    offsets_.swap(off2);
    neighbours_.swap(nb2);
    history_.swap(h2);
}

void VerletList::recordBuild(const core::Particles& p, double time, double range, int nthreads) {
    // 6. The ids and positions of this build, the row index, and what the rebuild test
    //    compares with.
    const std::size_t n = p.size();
    const auto& x = p.position();
    ids_ = p.id();
    x0_.resize(n);
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
    for (std::size_t i = 0; i < n; ++i) x0_[i] = x[i];
    deriveIndexes();
    builtRange_ = range;
    builtCut_ = 2.0 * p.maxRadius() + range + skin_;
    builtTime_ = time;
    ++builds_;
    ++revision_;
}

bool VerletList::needsRebuild(const core::Particles& p, const core::LeesEdwardsBox& box,
                              double time, double range) const {
    if (offsets_.size() != p.size() + 1 || range > builtRange_) return true;
    const auto& x = p.position();
    const std::size_t n = p.size();
    const int nthreads = std::max(1, std::min<int>(threads_, static_cast<int>(n / 256) + 1));
    double maxA2 = 0.0;
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) reduction(max      \
                                                                           : maxA2) \
    schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        maxA2 = std::max(maxA2, displacementSquared(i, x[i], box, time));
    return needsRebuild(maxA2, box, time, range, n);
}

bool VerletList::needsRebuild(double maxDisplacementSquared, const core::LeesEdwardsBox& box,
                              double time, double range, std::size_t count) const {
    if (offsets_.size() != count + 1 || range > builtRange_) return true;
    return skinUsedUp(std::sqrt(maxDisplacementSquared), box, builtCut_, time - builtTime_, skin_);
}

std::vector<std::size_t> VerletList::cellOrder(const core::Particles& p,
                                               const core::LeesEdwardsBox& box) const {
    const double h = box.length();
    const double rcMax = std::max(builtCut_, 2.0 * p.maxRadius() + skin_);
    const int nc = std::max(1, static_cast<int>(std::floor(h / rcMax)));
    const double cs = h / nc;
    const auto& x = p.position();
    const std::size_t n = p.size();
    const std::size_t ncell = static_cast<std::size_t>(nc) * nc * nc;
    std::vector<std::size_t> key(n), order(n);
    for (std::size_t i = 0; i < n; ++i)
        key[i] = static_cast<std::size_t>(
            (cellOf(x[i].y(), cs, nc) * nc + cellOf(x[i].z(), cs, nc)) * nc +
            cellOf(x[i].x(), cs, nc));
    if (ncell <= 4 * n + 4096) {
        // Counting sort by cell (y, z, x): stable, O(N).
        std::vector<std::size_t> start(ncell + 1, 0);
        for (std::size_t i = 0; i < n; ++i) ++start[key[i] + 1];
        for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
        for (std::size_t i = 0; i < n; ++i) order[start[key[i]]++] = i;
    } else {
        // A sparse box: fewer particles than cells.
        for (std::size_t i = 0; i < n; ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    }
    return order;
}

VerletList::State VerletList::exportState() const {
    return State{skin_, offsets_,    neighbours_, history_,   ids_,
                 x0_,   builtRange_, builtCut_,   builtTime_, builds_};
}

void VerletList::importState(State s) {
    auto fail = [](const std::string& what) {
        throw std::invalid_argument("VerletList::importState: " + what);
    };
    if (s.skin != skin_)
        fail("skin " + std::to_string(s.skin) + " m differs from this list's " +
             std::to_string(skin_) + " m");
    if (s.history.size() != s.neighbours.size()) fail("history and neighbours differ in length");
    if (s.offsets.empty()) {
        if (!s.neighbours.empty()) fail("pairs without row starts");
    } else {
        const std::size_t n = s.offsets.size() - 1;
        if (s.ids.size() != n || s.x0.size() != n) fail("ids or x0 do not match the row count");
        if (s.offsets.front() != 0 || s.offsets.back() != s.neighbours.size())
            fail("row starts do not span the pairs");
        for (std::size_t i = 0; i < n; ++i) {
            if (s.offsets[i + 1] < s.offsets[i]) fail("row starts decrease");
            for (std::uint32_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
                if (s.neighbours[k] <= i || s.neighbours[k] >= n ||
                    (k > s.offsets[i] && s.neighbours[k] <= s.neighbours[k - 1]))
                    fail("row " + std::to_string(i) + " is not j > i ascending");
        }
    }
    offsets_ = std::move(s.offsets);
    neighbours_ = std::move(s.neighbours);
    history_ = std::move(s.history);
    ids_ = std::move(s.ids);
    x0_ = std::move(s.x0);
    builtRange_ = s.builtRange;
    builtCut_ = s.builtCut;
    builtTime_ = s.builtTime;
    builds_ = s.builds;
    deriveIndexes();
    ++revision_;
}

void VerletList::deriveIndexes() {
    const std::size_t n = offsets_.empty() ? 0 : offsets_.size() - 1;
    rows_.resize(neighbours_.size());
    const int nt = std::max(1, std::min<int>(threads_, static_cast<int>(n / 64) + 1));
#pragma omp parallel for num_threads(nt) if (nt > 1) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k)
            rows_[k] = static_cast<std::uint32_t>(i);
}

}  // namespace pendular::neighbour
