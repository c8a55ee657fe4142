#include "ForceField.hpp"

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

PairSums ForceField::compute(const Particles& p, const LeesEdwardsBox& box, NeighbourList& list,
                             double dt, bool withSums) {
  // runtime flags become template parameters: no branches in the pair loop
  if (withLubrication)
    return withSums ? computeImpl<true, true>(p, box, list, dt)
                    : computeImpl<true, false>(p, box, list, dt);
  return withSums ? computeImpl<false, true>(p, box, list, dt)
                  : computeImpl<false, false>(p, box, list, dt);
}

template <bool Lub, bool Sums>
PairSums ForceField::computeImpl(const Particles& p, const LeesEdwardsBox& box,
                                 NeighbourList& list, double dt) {
  const std::size_t n = p.size();
  int nThreads = 1;
#ifdef _OPENMP
  nThreads = omp_get_max_threads();
#endif
  if (int(buffers_.size()) != nThreads) buffers_.assign(nThreads, {});
  std::vector<PairSums> sums(nThreads);
  const double offset = box.offset();

  // Rows split so that each thread gets the same number of pairs (rows of a
  // half list shrink with i): balanced, and the same split every step, so
  // each pair is always summed by the same thread in the same order.
  std::vector<std::size_t> rowBegin(nThreads + 1, n);
  const std::size_t nPairs = list.pairs();
  for (int t = 0; t <= nThreads; ++t) {
    const std::uint32_t target = std::uint32_t(nPairs * std::size_t(t) / std::size_t(nThreads));
    rowBegin[t] = std::size_t(std::lower_bound(list.rowStart.begin(), list.rowStart.end() - 1, target) -
                              list.rowStart.begin());
  }
  rowBegin[nThreads] = n;

#pragma omp parallel num_threads(nThreads)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    buffers_[t].assign(6 * n, 0.0);
    double* f = buffers_[t].data();  // fx | fy | fz | tx | ty | tz
    PairSums s;  // thread-local: no false sharing between the threads' sums

    for (std::size_t i = rowBegin[t]; i < rowBegin[t + 1]; ++i) {
      const Vec3 ri = p.position(i), vi = p.velocity(i), wi = p.spin(i);
      for (std::uint32_t k = list.rowStart[i]; k < list.rowStart[i + 1]; ++k) {
        const std::size_t j = list.partner[k];
        Vec3 rij;
        double dvx;
        box.minimumImage(ri, p.position(j), rij, dvx, offset);
        const double reach = p.radius[i] + p.radius[j];
        const double r2 = rij.squaredNorm();
        const double dij = 4.0 * p.radius[i] * p.radius[j] / (2.0 * reach);
        const double rmax = Lub ? reach + lubrication.hOuter * dij : reach;
        if (r2 >= rmax * rmax) {
          if (list.hx[k] != 0.0 || list.hy[k] != 0.0 || list.hz[k] != 0.0)
            list.hx[k] = list.hy[k] = list.hz[k] = 0.0;  // separated: history dropped
          continue;
        }
        const PairGeometry g = pairGeometry(rij, p.radius[i], p.radius[j]);
        Vec3 dv = vi - p.velocity(j);
        dv.x() -= dvx;  // velocity of j's nearest image
        const Vec3 vt = tangentialSurfaceVelocity(g, dv, wi, p.spin(j));

        Vec3 F = Vec3::Zero(), Ti = Vec3::Zero(), Tj = Vec3::Zero();
        if (g.h < 0.0) {
          Vec3 hist(list.hx[k], list.hy[k], list.hz[k]);
          const PairForce c = demShear::contact(contact, g, vt, dt, hist);
          list.hx[k] = hist.x();
          list.hy[k] = hist.y();
          list.hz[k] = hist.z();
          const Vec3 fc = c.force();
          F += fc;
          Ti += c.torqueI(g);
          Tj += c.torqueJ(g);
          if (Sums) {
            s.contactVirial += rij * fc.transpose();
            s.contactFabric += g.n * g.n.transpose();
            ++s.contacts;
            s.contactByAngle[angleBin(g.n.x(), g.n.y())] += fc.norm();
          }
        } else if (list.hx[k] != 0.0 || list.hy[k] != 0.0 || list.hz[k] != 0.0) {
          list.hx[k] = list.hy[k] = list.hz[k] = 0.0;  // out of contact: history dropped
        }
        const bool lubricated = Lub && lubricationActs(lubrication, g);
        if (lubricated) {
          const PairForce l = demShear::lubrication(lubrication, g, dv, vt);
          const Vec3 fl = l.force();
          F += fl;
          Ti += l.torqueI(g);
          Tj += l.torqueJ(g);
          if (Sums) {
            s.fluidVirial += rij * fl.transpose();
            s.lubByAngle[angleBin(g.n.x(), g.n.y())] += fl.norm();
            if (g.h > 0.0) {
              s.lubFabric += g.n * g.n.transpose();
              ++s.lubricated;
            }
          }
        }
        if (Sums && (g.h < 0.0 || lubricated)) {
          // peculiar relative velocity: the streaming difference is gammaDot r_ij.y
          const double wx = dv.x() - box.gammaDot * rij.y(), wy = dv.y();
          s.relVelByAngle[angleBin(wx, wy)] += std::hypot(wx, wy);
        }
        f[i] += F.x();
        f[n + i] += F.y();
        f[2 * n + i] += F.z();
        f[j] -= F.x();
        f[n + j] -= F.y();
        f[2 * n + j] -= F.z();
        f[3 * n + i] += Ti.x();
        f[4 * n + i] += Ti.y();
        f[5 * n + i] += Ti.z();
        f[3 * n + j] += Tj.x();
        f[4 * n + j] += Tj.y();
        f[5 * n + j] += Tj.z();
      }
    }
    sums[t] = s;
  }

  // reduce in thread order
  for (auto* v : {&fx, &fy, &fz, &tx, &ty, &tz}) v->assign(n, 0.0);
  std::vector<double>* out[6] = {&fx, &fy, &fz, &tx, &ty, &tz};
#pragma omp parallel for schedule(static)
  for (long li = 0; li < long(n); ++li) {
    for (int c = 0; c < 6; ++c) {
      double acc = 0.0;
      for (int t = 0; t < nThreads; ++t) acc += buffers_[t][c * n + li];
      (*out[c])[li] = acc;
    }
  }
  PairSums total;
  for (const PairSums& s : sums) total += s;
  return total;
}

template PairSums ForceField::computeImpl<true, true>(const Particles&, const LeesEdwardsBox&,
                                                      NeighbourList&, double);
template PairSums ForceField::computeImpl<true, false>(const Particles&, const LeesEdwardsBox&,
                                                       NeighbourList&, double);
template PairSums ForceField::computeImpl<false, true>(const Particles&, const LeesEdwardsBox&,
                                                       NeighbourList&, double);
template PairSums ForceField::computeImpl<false, false>(const Particles&, const LeesEdwardsBox&,
                                                        NeighbourList&, double);

}  // namespace demShear
