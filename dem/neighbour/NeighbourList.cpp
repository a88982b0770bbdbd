#include "dem/neighbour/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace dem {

bool NeighbourList::needsRebuild(const ParticleStore& p) const {
    const int n = p.nLocal();
    if (static_cast<int>(buildPosition.size()) != n || static_cast<int>(rowStart.size()) != n + 1) return true;
    // Single precision is enough here: its rounding (1e-7 of the coordinates) is far
    // below skin/2 for any sensible skin, and it saves 12 bytes per particle.
    const float lim2 = static_cast<float>(0.25 * skin * skin);
    for (int i = 0; i < n; ++i)
        if ((p.position[i].cast<float>() - buildPosition[i]).squaredNorm() > lim2) return true;
    return false;
}

namespace {

template <class T>
void release(std::vector<T>& v) {
    std::vector<T>().swap(v);
}

}  // namespace

void NeighbourList::saveHistory(const ParticleStore& p, RowHistory& pairs, RowHistory& wallRows) const {
    pairs.save(rowStart, partner, history, &p.id, p.nLocal());
    wallRows.save(wallRowStart, wallPartner, wallHistory, nullptr, p.nLocal());
}

void NeighbourList::rebuild(ParticleStore& p, const Domain& domain, const std::vector<Wall>& walls,
                            Decomposition* dec, const AttachedArrays& attached, const AttachedArrays& rotating) {
    // 1. Keep the non-zero histories, then free the old lists (peak memory).
    RowHistory pairSaved, wallSaved;
    saveHistory(p, pairSaved, wallSaved);
    rebuildFrom(p, domain, walls, std::move(pairSaved), std::move(wallSaved), dec, true, attached, rotating);
}

void NeighbourList::rebuildFrom(ParticleStore& p, const Domain& domain, const std::vector<Wall>& walls,
                                RowHistory pairSaved, RowHistory wallSaved, Decomposition* dec, bool remap,
                                const AttachedArrays& attached, const AttachedArrays& rotating) {
    release(partner);
    release(history);
    release(wallPartner);
    release(wallHistory);

    // 2. Domain rules: wrap, rotate histories of particles that crossed a rotational seam.
    std::vector<int> crossing;
    std::vector<Transform> crossingMaps;
    if (remap) domain.remap(p, crossing, crossingMaps);
    for (int i = 0; i < static_cast<int>(crossing.size()); ++i)
        if (crossing[i] >= 0) {
            const Mat3& r = crossingMaps[crossing[i]].rotation;
            pairSaved.rotateRow(i, r);
            wallSaved.rotateRow(i, r);
            // The energy ledger's v, w, F, T of the step in progress turn with the
            // particle: the work identity pairs them with the rotated v(t+dt), F(t+dt).
            for (std::vector<Vec3>* a : rotating)
                if (i < static_cast<int>(a->size())) (*a)[i] = r * (*a)[i];
        }
    // 2b. With a decomposition: particles that left this rank's subdomain move to their
    // owners, each with its rows of history (the pair's row is its smaller id's).
    if (dec) dec->migrate(p, domain, pairSaved, wallSaved, attached);
    const int n = p.nLocal();

    // The cutoff of every rank (images must be found with the largest radius anywhere).
    const double cut = dec ? dec->maxOverRanks(2 * p.maxRadius()) + skin : cutoff(p);
    lastOrder.clear();
    if (sortInterval > 0 && builds % sortInterval == 0 && n > 1) {
        // Row order (z, y, x) of cells of the cutoff's size over the domain box, the order
        // in which the linked cells are visited (clamped: a particle just past a wall or
        // seam goes into the edge cell). Measured on the 141 570-sphere paper scene: it
        // matches the lattice order (1.0e7 against 1.0e7 particle-steps/s) and restores it
        // from a shuffled order (2.98e6 -> 1.08e7); a Morton (Z-curve) order was 10-35 %
        // slower than both.
        // With a decomposition cut across a box axis, that axis goes slowest: the rows
        // near the cut faces (the ones with partners on other ranks) are then two runs,
        // which Simulation's overlapped force return needs (the order is as local).
        const int cutAxis = dec ? dec->cutAxis() : -1;
        const int slow = cutAxis >= 0 ? cutAxis : 2;
        const int mid = slow == 2 ? 1 : 2, fast = slow == 0 ? 1 : 0;
        std::vector<std::uint64_t> key(n);
        const Vec3 lo = domain.lo, len = domain.length();
        std::uint32_t nc[3];
        for (int d = 0; d < 3; ++d)
            nc[d] = static_cast<std::uint32_t>(std::min(2097151.0, std::max(1.0, std::floor(len[d] / cut))));
        for (int i = 0; i < n; ++i) {
            std::uint32_t c[3];
            for (int d = 0; d < 3; ++d) {
                const double f = std::floor((p.position[i][d] - lo[d]) / len[d] * nc[d]);
                c[d] = static_cast<std::uint32_t>(std::min(std::max(f, 0.0), static_cast<double>(nc[d] - 1)));
            }
            key[i] = (static_cast<std::uint64_t>(c[slow]) * nc[mid] + c[mid]) * nc[fast] + c[fast];
        }
        lastOrder.resize(n);
        for (int i = 0; i < n; ++i) lastOrder[i] = i;
        std::stable_sort(lastOrder.begin(), lastOrder.end(), [&](int a, int b) { return key[a] < key[b]; });
        p.permuteLocals(lastOrder);
        pairSaved.selectRows(lastOrder);
        wallSaved.selectRows(lastOrder);
    }
    if (dec)
        dec->makeGhosts(p, domain, cut);
    else
        domain.makeGhosts(p, cut);
    const int nAll = p.size();

    // 3. Linked cells over the bounding box of the locals and ghosts, counting sort. Not
    // the domain's box: on one of many ranks that would be mostly empty cells (the lists
    // do not depend on the grid: a row is every partner within the cutoff, sorted).
    {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
    Vec3 hi = -lo;
    for (int i = 0; i < nAll; ++i) {
        lo = lo.cwiseMin(p.position[i]);
        hi = hi.cwiseMax(p.position[i]);
    }
    if (nAll == 0) lo = hi = domain.lo;
    // Within the domain's box grown by the cutoff (ghosts live there): one escaped particle
    // must not coarsen every cell through the cell cap below; the edge cells take it.
    lo = lo.cwiseMax(domain.lo - Vec3::Constant(cut));
    hi = hi.cwiseMin(domain.lo + domain.length() + Vec3::Constant(cut));
    hi = hi.cwiseMax(lo);
    lo -= Vec3::Constant(cut);
    const Vec3 ext = hi - lo + Vec3::Constant(cut);
    int nc[3];
    double inv[3];
    for (int d = 0; d < 3; ++d) nc[d] = std::max(1, static_cast<int>(std::floor(ext[d] / cut)));
    // Cells only need to be >= the cutoff: cap the count of huge, sparse domains.
    const double maxCells = 8.0 * nAll + 1e6;
    while (static_cast<double>(nc[0]) * nc[1] * nc[2] > maxCells) {
        int d = 0;
        for (int e = 1; e < 3; ++e) if (nc[e] > nc[d]) d = e;
        nc[d] = std::max(1, nc[d] / 2);
    }
    for (int d = 0; d < 3; ++d) inv[d] = nc[d] / ext[d];
    auto cellCoord = [&](const Vec3& x, int d) {
        int c = static_cast<int>(std::floor((x[d] - lo[d]) * inv[d]));
        return std::min(std::max(c, 0), nc[d] - 1);
    };
    const int nCells = nc[0] * nc[1] * nc[2];
    std::vector<int> cellOf(nAll), cellStart(nCells + 1, 0), sorted(nAll);
    for (int i = 0; i < nAll; ++i) {
        const Vec3& x = p.position[i];
        cellOf[i] = (cellCoord(x, 2) * nc[1] + cellCoord(x, 1)) * nc[0] + cellCoord(x, 0);
        ++cellStart[cellOf[i] + 1];
    }
    for (int c = 0; c < nCells; ++c) cellStart[c + 1] += cellStart[c];
    {
        std::vector<int> fill(cellStart.begin(), cellStart.end() - 1);
        for (int i = 0; i < nAll; ++i) sorted[fill[cellOf[i]]++] = i;
    }

    // 4. Rows. Two passes (count, fill) so the arrays are allocated exactly once.
    auto ownerId = [&](int j) { return p.id[j]; };  // ghosts carry their owner's id
    auto forEachPartner = [&](int i, auto&& emit) {
        const Vec3& xi = p.position[i];
        const double ri = p.radius[i];
        const Id idi = p.id[i];
        const int cx = cellCoord(xi, 0), cy = cellCoord(xi, 1), cz = cellCoord(xi, 2);
        for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nc[2] - 1); ++z)
            for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, nc[1] - 1); ++y)
                for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nc[0] - 1); ++x) {
                    const int c = (z * nc[1] + y) * nc[0] + x;
                    for (int s = cellStart[c]; s < cellStart[c + 1]; ++s) {
                        const int j = sorted[s];
                        if (ownerId(j) <= idi) continue;  // row of the smaller id; skips self-images
                        const double rc = ri + p.radius[j] + skin;
                        if ((p.position[j] - xi).squaredNorm() < rc * rc) emit(j);
                    }
                }
    };
    rowStart.assign(n + 1, 0);
    for (int i = 0; i < n; ++i) {
        int cnt = 0;
        forEachPartner(i, [&](int) { ++cnt; });
        rowStart[i + 1] = rowStart[i] + cnt;
    }
    partner.resize(rowStart[n]);
    for (int i = 0; i < n; ++i) {
        int k = rowStart[i];
        const int k0 = k;
        forEachPartner(i, [&](int j) { partner[k++] = j; });
        // Deterministic order within a row (by partner index) for reproducible sums.
        std::sort(partner.begin() + k0, partner.begin() + k);
    }
    }  // cell arrays freed here, before the histories are allocated
    history.assign(rowStart[n], Vec3::Zero());
    for (int i = 0; i < n; ++i)
        for (int k = rowStart[i]; k < rowStart[i + 1]; ++k) history[k] = pairSaved.find(i, p.id[partner[k]]);

    // 5. Wall rows: walls within R + skin of the centre.
    wallRowStart.assign(n + 1, 0);
    const int nw = static_cast<int>(walls.size());
    Vec3 nrm;
    for (int i = 0; i < n; ++i) {
        int cnt = 0;
        for (int w = 0; w < nw; ++w)
            if (walls[w].distance(p.position[i], nrm) < p.radius[i] + skin) ++cnt;
        wallRowStart[i + 1] = wallRowStart[i] + cnt;
    }
    wallPartner.resize(wallRowStart[n]);
    wallHistory.assign(wallRowStart[n], Vec3::Zero());
    for (int i = 0; i < n; ++i) {
        int k = wallRowStart[i];
        for (int w = 0; w < nw; ++w)
            if (walls[w].distance(p.position[i], nrm) < p.radius[i] + skin) {
                wallPartner[k] = w;
                wallHistory[k] = wallSaved.find(i, w);
                ++k;
            }
    }

    buildPosition.resize(n);
    for (int i = 0; i < n; ++i) buildPosition[i] = p.position[i].cast<float>();
    ++builds;
}

std::size_t NeighbourList::bytes() const {
    return rowStart.capacity() * sizeof(int) + partner.capacity() * sizeof(int) +
           history.capacity() * sizeof(Vec3) + wallRowStart.capacity() * sizeof(int) +
           wallPartner.capacity() * sizeof(int) + wallHistory.capacity() * sizeof(Vec3) +
           buildPosition.capacity() * sizeof(Eigen::Vector3f);
}

std::vector<std::pair<Id, Id>> bruteForcePairs(const ParticleStore& p, double skin) {
    std::vector<std::pair<Id, Id>> out;
    for (int i = 0; i < p.nLocal(); ++i)
        for (int j = 0; j < p.size(); ++j) {
            if (p.id[j] <= p.id[i]) continue;
            const double rc = p.radius[i] + p.radius[j] + skin;
            if ((p.position[j] - p.position[i]).squaredNorm() < rc * rc) out.emplace_back(p.id[i], p.id[j]);
        }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::pair<Id, Id>> listedPairs(const ParticleStore& p, const NeighbourList& nl) {
    std::vector<std::pair<Id, Id>> out;
    for (int i = 0; i < p.nLocal(); ++i)
        for (int k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k) out.emplace_back(p.id[i], p.id[nl.partner[k]]);
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace dem
