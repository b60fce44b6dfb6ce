// Half Verlet list built from linked cells, with a Lees–Edwards-aware rebuild test.
#include "neighbour/VerletList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pendular::neighbour {

namespace {
constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

int cellOf(double x, double cellSize, int n) {
    int c = static_cast<int>(std::floor(x / cellSize));
    return std::clamp(c, 0, n - 1);
}

int wrapIndex(int c, int n) { return ((c % n) + n) % n; }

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
}  // namespace

VerletList::VerletList(double skin) : skin_(skin) {
    if (!(skin > 0.0)) throw std::invalid_argument("VerletList: skin must be positive");
}

void VerletList::collectCandidates(const core::Particles& p, const core::LeesEdwardsBox& box,
                                   double range, std::vector<std::uint32_t>& pi,
                                   std::vector<std::uint32_t>& pj) const {
    const std::size_t n = p.size();
    const auto& x = p.position();
    const auto& r = p.radius();
    const double h = box.length();
    const double rcMax = 2.0 * p.maxRadius() + range + skin_;
    // Cells at least r_cut wide; no more cells than about 2 per particle (a huge, sparse box
    // would otherwise allocate a cell array far larger than the particles).
    const int ncMax = std::max(3, static_cast<int>(std::cbrt(2.0 * static_cast<double>(n))));
    const int nc = std::min(ncMax, static_cast<int>(std::floor(h / rcMax)));

    auto consider = [&](std::size_t i, std::size_t j) {
        Vec3 d = x[i] - x[j];
        box.minimumImage(d);
        const double rc = r[i] + r[j] + range + skin_;
        if (d.squaredNorm() < rc * rc) {
            pi.push_back(static_cast<std::uint32_t>(i));
            pj.push_back(static_cast<std::uint32_t>(j));
        }
    };

    if (nc < 3) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) consider(i, j);
        return;
    }

    // Linked cells by counting sort; cell index (cy * nc + cz) * nc + cx.
    const double cs = h / nc;
    const std::size_t ncell = static_cast<std::size_t>(nc) * nc * nc;
    std::vector<std::uint32_t> start(ncell + 1, 0), members(n), cellOfParticle(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int cx = cellOf(x[i].x(), cs, nc), cy = cellOf(x[i].y(), cs, nc),
                  cz = cellOf(x[i].z(), cs, nc);
        cellOfParticle[i] = static_cast<std::uint32_t>((cy * nc + cz) * nc + cx);
        ++start[cellOfParticle[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) members[fill[cellOfParticle[i]]++] = static_cast<std::uint32_t>(i);
    }

    for (std::size_t i = 0; i < n; ++i) {
        const int cx = cellOf(x[i].x(), cs, nc), cy = cellOf(x[i].y(), cs, nc),
                  cz = cellOf(x[i].z(), cs, nc);
        for (int dy = -1; dy <= 1; ++dy) {
            const int ny = cy + dy;
            // Rows across the y boundary are displaced by the Lees–Edwards offset: the image
            // above sits at x + Δ, the image below at x − Δ. Search the x cells around x_i ∓ Δ.
            int xlo = cx - 1, xhi = cx + 1;
            if (ny >= nc || ny < 0) {
                const double xc = x[i].x() + (ny >= nc ? -box.offset() : box.offset());
                xlo = static_cast<int>(std::floor((xc - rcMax) / cs));
                xhi = static_cast<int>(std::floor((xc + rcMax) / cs));
                if (xhi - xlo + 1 > nc) xhi = xlo + nc - 1;
            }
            const int wy = wrapIndex(ny, nc);
            for (int dz = -1; dz <= 1; ++dz) {
                const int wz = wrapIndex(cz + dz, nc);
                for (int kx = xlo; kx <= xhi; ++kx) {
                    const int wx = wrapIndex(kx, nc);
                    const std::size_t c = static_cast<std::size_t>((wy * nc + wz) * nc + wx);
                    for (std::uint32_t m = start[c]; m < start[c + 1]; ++m) {
                        const std::size_t j = members[m];
                        if (j > i) consider(i, j);
                    }
                }
            }
        }
    }
}

void VerletList::build(const core::Particles& p, const core::LeesEdwardsBox& box, double time,
                       double range) {
    const std::size_t n = p.size();
    std::vector<std::uint32_t> pi, pj;
    pi.reserve(n * 8);
    pj.reserve(n * 8);
    collectCandidates(p, box, range, pi, pj);

    // Carry history by particle id from the previous list.
    std::vector<PairHistory> hist(pi.size());
    std::vector<char> matched(neighbours_.size(), 0);
    const auto& id = p.id();
    if (!neighbours_.empty()) {
        std::int64_t maxId = -1;
        for (auto a : ids_) maxId = std::max(maxId, a);
        std::vector<std::size_t> oldIndex(static_cast<std::size_t>(maxId + 1), none);
        for (std::size_t k = 0; k < ids_.size(); ++k) oldIndex[static_cast<std::size_t>(ids_[k])] = k;
        auto oldOf = [&](std::int64_t a) {
            return a <= maxId ? oldIndex[static_cast<std::size_t>(a)] : none;
        };
        for (std::size_t q = 0; q < pi.size(); ++q) {
            const std::size_t oi = oldOf(id[pi[q]]), oj = oldOf(id[pj[q]]);
            if (oi == none || oj == none) continue;
            const std::size_t lo = std::min(oi, oj), hi = std::max(oi, oj);
            for (std::uint32_t k = offsets_[lo]; k < offsets_[lo + 1]; ++k) {
                if (neighbours_[k] == hi) {
                    // pi[q] < pj[q]: the old order of the pair is kept when oi < oj.
                    hist[q] = oi < oj ? history_[k] : seenFromOtherSide(history_[k]);
                    matched[k] = 1;
                    break;
                }
            }
        }
        // A pair holding a liquid bridge is never dropped, however far apart.
        const auto newIndex = p.indexOfId();
        for (std::size_t oi = 0; oi + 1 < offsets_.size(); ++oi) {
            for (std::uint32_t k = offsets_[oi]; k < offsets_[oi + 1]; ++k) {
                if (matched[k] || !history_[k].hasBridge) continue;
                const auto a = static_cast<std::size_t>(ids_[oi]);
                const auto b = static_cast<std::size_t>(ids_[neighbours_[k]]);
                if (a >= newIndex.size() || b >= newIndex.size()) continue;
                const std::size_t i = newIndex[a], j = newIndex[b];
                if (i >= n || j >= n) continue;
                pi.push_back(static_cast<std::uint32_t>(std::min(i, j)));
                pj.push_back(static_cast<std::uint32_t>(std::max(i, j)));
                hist.push_back(i < j ? history_[k] : seenFromOtherSide(history_[k]));
            }
        }
    }

    // Compressed rows by counting sort on i; j ascending within a row for locality.
    offsets_.assign(n + 1, 0);
    for (auto i : pi) ++offsets_[i + 1];
    for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
    std::vector<std::uint32_t> order(pi.size());
    {
        std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
        for (std::size_t q = 0; q < pi.size(); ++q) order[fill[pi[q]]++] = static_cast<std::uint32_t>(q);
    }
    for (std::size_t i = 0; i < n; ++i)
        std::sort(order.begin() + offsets_[i], order.begin() + offsets_[i + 1],
                  [&](std::uint32_t a, std::uint32_t b) { return pj[a] < pj[b]; });
    neighbours_.resize(pi.size());
    history_.resize(pi.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        neighbours_[k] = pj[order[k]];
        history_[k] = hist[order[k]];
    }

    ids_ = id;
    x0_ = p.position();
    builtRange_ = range;
    builtCut_ = 2.0 * p.maxRadius() + range + skin_;
    builtTime_ = time;
    ++builds_;
}

bool VerletList::needsRebuild(const core::Particles& p, const core::LeesEdwardsBox& box,
                              double time, double range) const {
    if (offsets_.size() != p.size() + 1 || range > builtRange_) return true;
    const double tau = time - builtTime_;
    const double gamma = box.shearRate();
    const double affine = std::abs(gamma) * builtCut_ * tau;
    const double half = 0.5 * box.length();
    const auto& x = p.position();
    double maxA2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        Vec3 a = x[i] - x0_[i];
        a.x() -= gamma * (x0_[i].y() - half) * tau;
        box.minimumImage(a);
        maxA2 = std::max(maxA2, a.squaredNorm());
    }
    return 2.0 * std::sqrt(maxA2) + affine > skin_;
}

std::vector<std::size_t> VerletList::cellOrder(const core::Particles& p,
                                               const core::LeesEdwardsBox& box) const {
    const double h = box.length();
    const double rcMax = std::max(builtCut_, 2.0 * p.maxRadius() + skin_);
    const int nc = std::max(1, static_cast<int>(std::floor(h / rcMax)));
    const double cs = h / nc;
    const auto& x = p.position();
    std::vector<std::size_t> key(p.size()), order(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        key[i] = static_cast<std::size_t>(
            (cellOf(x[i].y(), cs, nc) * nc + cellOf(x[i].z(), cs, nc)) * nc + cellOf(x[i].x(), cs, nc));
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    return order;
}

}  // namespace pendular::neighbour
