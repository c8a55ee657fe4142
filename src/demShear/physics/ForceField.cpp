#include "ForceField.hpp"

#include <algorithm>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demShear {

PairSums ForceField::compute(const Particles& p, const LeesEdwardsBox& box, NeighbourList& list,
                             double dt, bool withSums) {
  return dispatch(p, box, list, dt, withSums, nullptr, nullptr);
}

PairSums ForceField::computeKickDamp(Particles& p, const LeesEdwardsBox& box, NeighbourList& list,
                                     double dt, bool withSums, const OwnedBody& kick) {
  return dispatch(p, box, list, dt, withSums, &p, &kick);
}

PairSums ForceField::dispatch(const Particles& p, const LeesEdwardsBox& box, NeighbourList& list,
                              double dt, bool withSums, Particles* moved, const OwnedBody* kick) {
  // runtime flags become template parameters: no branches in the pair loop
  if (withLubrication)
    return withSums ? computeImpl<true, true>(p, box, list, dt, moved, kick)
                    : computeImpl<true, false>(p, box, list, dt, moved, kick);
  return withSums ? computeImpl<false, true>(p, box, list, dt, moved, kick)
                  : computeImpl<false, false>(p, box, list, dt, moved, kick);
}

template <bool Lub, bool Sums>
PairSums ForceField::computeImpl(const Particles& p, const LeesEdwardsBox& box,
                                 NeighbourList& list, double dt, Particles* moved,
                                 const OwnedBody* kick) {
  const std::size_t n = p.size();
  // the list's pair ranges are the ones of this force field
  if (list.gapFactor != gapFactor() || list.margin.size() != list.partner.size())
    throw std::logic_error("ForceField::compute: the neighbour list was built for another range");
  updatePairConstants(p, list);
  const PairConstants* pc = pairConstants_.data();
  int nThreads = 1;
#ifdef _OPENMP
  nThreads = omp_get_max_threads();
#endif
  if (int(buffers_.size()) != nThreads) buffers_.assign(nThreads, {});
  const bool implicitNormal = Lub && implicitNormalLubrication;
  const bool tangentialLub = lubrication.tangential != TangentialLubrication::None;
  if (implicitNormal) {
    // an even number of slabs no thinner than the largest range, a multiple
    // of 4 where the box allows it (then two threads share each colour evenly,
    // and in the first colour each touches only its own half of the box); the
    // count follows from the box alone, never from the thread count: the
    // sweep order must not depend on it
    // (a hair thicker than the cutoff: a pair of spheres just in range must
    // not reach a slab beyond the next by the round-off of z S/L)
    const int fit = int(box.L.z() / (list.cutoff * (1.0 + 1e-9)));
    slabs_ = fit >= 4 ? fit - fit % 4 : (fit >= 2 ? 2 : 1);
    if (int(dampers_.size()) != nThreads) dampers_.assign(nThreads, {});
  }
  const double slabsPerLength = double(slabs_) / box.L.z();
  halfStep_ = 0.5 * dt;  // the dampers' half step
  std::vector<PairSums> sums(nThreads);
  const double offset = box.offset();
  const double listMoved = list.moved();

  // Rows split so that each thread gets the same estimated work (rows of a
  // half list shrink with i, and rows differ in how many of their pairs
  // interact): fixed between list builds, so each pair is always summed by
  // the same thread in the same order.
  std::vector<std::size_t>& rowBegin = owned_;
  rowBegin.assign(std::size_t(nThreads) + 1, n);
  const double work = list.workStart.back();
  for (int t = 0; t < nThreads; ++t) {
    const double target = work * double(t) / double(nThreads);
    rowBegin[t] = std::size_t(std::lower_bound(list.workStart.begin(), list.workStart.end() - 1, target) -
                              list.workStart.begin());
  }
  rowBegin[nThreads] = n;

  // Per-thread force buffers: fx | fy | fz | tx | ty | tz, then one flag per
  // block of kBlock particles that this thread wrote to. The buffers stay
  // zero between calls (the reduction clears what it read), so a thread
  // touches only the blocks of its own rows and of their partners, and the
  // reduction reads another thread's buffer only where that thread wrote:
  // with particles numbered by position, each thread's data stays in its
  // own core's cache.
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  const std::size_t flags = 6 * n;
  std::vector<double> * const out[6] = {&fx, &fy, &fz, &tx, &ty, &tz};
  for (auto* v : out) v->resize(n);
  // the sums of a damper sweep in the same region (see computeKickDamp)
  const bool sweep = kick && hasDampers();
  std::vector<PairSums> sweepSums(sweep && Sums ? std::size_t(slabs_) : 0);
  // One parallel region: the pair loop, then (after a barrier) each thread
  // adds up the forces of its own rows, then kicks them (computeKickDamp),
  // and after another barrier the damper sweep
#pragma omp parallel num_threads(nThreads)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    if (buffers_[t].size() != flags + blocks + kPad) buffers_[t].assign(flags + blocks + kPad, 0.0);
    double* f = buffers_[t].data();
    std::fill(f + flags, f + flags + blocks, 0.0);
    if (implicitNormal) {
      std::vector<DamperSlab>& mine = dampers_[t];
      if (int(mine.size()) != slabs_) mine.assign(std::size_t(slabs_), {});
      for (DamperSlab& d : mine) {
        d.dampers.clear();
        d.samples.clear();
      }
    }
    PairSums s;  // thread-local: no false sharing between the threads' sums

    const double h = halfStep_;
    // the pairs of a row within range: found first (no branch on the
    // outcome), then their forces
    struct InRange {
      std::uint32_t k;
      double dvx;
      Vec3 rij;
    };
    std::vector<InRange> near;
    for (std::size_t i = rowBegin[t]; i < rowBegin[t + 1]; ++i) {
      const Vec3 ri = p.position(i), vi = p.velocity(i), wi = p.spin(i);
      f[flags + i / kBlock] = 1.0;
      Vec3 Fi = Vec3::Zero(), Tsum = Vec3::Zero();  // row sums on i, added once
      near.resize(list.rowStart[i + 1] - list.rowStart[i]);
      std::size_t found = 0;
      for (std::uint32_t k = list.rowStart[i]; k < list.rowStart[i + 1]; ++k) {
        // this and the rest of the row (sorted by margin) out of range since
        // the build (see NeighbourList): never in contact since, so no history
        // to drop either
        if (list.margin[k] > listMoved) break;
        const std::size_t j = list.partner[k];
        double dx = ri.x() - p.x[j], dy = ri.y() - p.y[j], dz = ri.z() - p.z[j], dvx;
        box.minimumImage(dx, dy, dz, dvx, offset);
        const bool in = dx * dx + dy * dy + dz * dz < list.range2[k];
        near[found] = {k, dvx, Vec3(dx, dy, dz)};
        found += in;
        const double keep = in ? 1.0 : 0.0;  // separated: history dropped
        list.hx[k] *= keep;
        list.hy[k] *= keep;
        list.hz[k] *= keep;
      }
      for (std::size_t q = 0; q < found; ++q) {
        const std::uint32_t k = near[q].k;
        const std::size_t j = list.partner[k];
        const Vec3& rij = near[q].rij;
        const double dvx = near[q].dvx;
        const PairGeometry g = pairGeometry(rij, p.radius[i], p.radius[j], pc[k].dij);
        Vec3 dv = vi - p.velocity(j);
        dv.x() -= dvx;  // velocity of j's nearest image
        const Vec3 wj = p.spin(j);
        const Vec3 vt = tangentialSurfaceVelocity(g, dv, wi, wj);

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
            if (dt > 0.0) s.frictionDissipation += c.slipped / dt;
            s.contactVirial += rij * fc.transpose();
            s.contactFabric += g.n * g.n.transpose();
            ++s.contacts;
            addRadial(s.contactRadial, g.n, fc);
          }
        } else if (list.hx[k] != 0.0 || list.hy[k] != 0.0 || list.hz[k] != 0.0) {
          list.hx[k] = list.hy[k] = list.hz[k] = 0.0;  // out of contact: history dropped
        }
        const bool lubricated = Lub && lubricationActs(lubrication, g);
        if (lubricated) {
          PairForce l;
          if (implicitNormal) {
            // the normal part is dampNormalLubrication's; eqs. 1a-1b with the
            // pair's factors (the coefficient functions of PairForces.hpp)
            const double inverseGap = 1.0 / lubricationGap(lubrication, g.h, g.dij);
            if (tangentialLub)
              l.tangential = -(pc[k].lub.tangential * std::log(g.dij * inverseGap)) *
                             lubricatedTangentialVelocity(lubrication.tangential, g, dv, vt);
            l.torque = lubrication.torque;
            // the slab of the lower sphere: the upper one is in the same or the next slab
            const double zLower = rij.z() > 0.0 ? p.z[j] : ri.z();
            const int slab = std::min(slabs_ - 1, int(zLower * slabsPerLength));
            // the exponential integrator's factors over the half step h, y = c h/m_eff:
            // v_n -> v_n exp(-y) + a_n h (phi1(y) - exp(-y)), phi1(y) = (1 - e^-y)/y
            const double y = pc[k].lub.normal * inverseGap * h * pc[k].invMEff;
            const double em1 = std::expm1(-y);
            const double gain = h * (y > 0.0 ? -em1 / y - (1.0 + em1) : 0.0);
            DamperSlab& into = dampers_[t][std::size_t(slab)];
            into.dampers.push_back({std::uint32_t(i), std::uint32_t(j), pc[k].mEff * em1,
                                    pc[k].mEff * gain, dvx, g.n});
            if (Sums) into.samples.push_back({g.r, l.tangential});
          } else {
            l = demShear::lubrication(lubrication, g, dv, vt);
          }
          const Vec3 fl = l.force();
          const Vec3 tli = l.torqueI(g), tlj = l.torqueJ(g);
          F += fl;
          Ti += tli;
          Tj += tlj;
          if (Sums) {
            s.lubricationDissipation -= fl.dot(dv) + tli.dot(wi) + tlj.dot(wj);
            s.fluidVirial += rij * fl.transpose();
            if (!implicitNormal) addRadial(s.lubRadial, g.n, fl);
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
        f[flags + j / kBlock] = 1.0;
        Fi += F;
        Tsum += Ti;
        f[j] -= F.x();
        f[n + j] -= F.y();
        f[2 * n + j] -= F.z();
        f[3 * n + j] += Tj.x();
        f[4 * n + j] += Tj.y();
        f[5 * n + j] += Tj.z();
      }
      f[i] += Fi.x();
      f[n + i] += Fi.y();
      f[2 * n + i] += Fi.z();
      f[3 * n + i] += Tsum.x();
      f[4 * n + i] += Tsum.y();
      f[5 * n + i] += Tsum.z();
    }
    sums[t] = s;
#pragma omp barrier

    // reduce in thread order (the same order for every particle and step),
    // each thread its own rows, block by block: only the buffers of the
    // threads that wrote to a block are read, and cleared
    std::vector<double*> writers;
    writers.reserve(std::size_t(nThreads));
    for (std::size_t i0 = rowBegin[t]; i0 < rowBegin[t + 1];) {
      const std::size_t block = i0 / kBlock, i1 = std::min(rowBegin[t + 1], (block + 1) * kBlock);
      writers.clear();
      for (int u = 0; u < nThreads; ++u)
        if (buffers_[u][flags + block] != 0.0) writers.push_back(buffers_[u].data());
      for (int c = 0; c < 6; ++c) {
        double* o = out[c]->data();
        const std::size_t off = std::size_t(c) * n;
        for (std::size_t i = i0; i < i1; ++i) o[i] = 0.0;
        for (double* w : writers)
          for (std::size_t i = i0; i < i1; ++i) {
            o[i] += w[off + i];
            w[off + i] = 0.0;
          }
      }
      i0 = i1;
    }
    if (kick) {
      (*kick)(rowBegin[t], rowBegin[t + 1]);  // this thread's particles: their forces are summed
      if (sweep) {
#pragma omp barrier
        sweepDampers(*moved, Sums ? &sweepSums : nullptr);
      }
    }
  }
  PairSums total;
  for (const PairSums& s : sums) total += s;
  for (const PairSums& s : sweepSums) total += s;  // in slab order
  return total;
}

void ForceField::updatePairConstants(const Particles& p, const NeighbourList& list) {
  const bool sameParams = constantsParams_.etaF == lubrication.etaF &&
                          constantsParams_.hInner == lubrication.hInner &&
                          constantsParams_.hOuter == lubrication.hOuter &&
                          constantsParams_.tangential == lubrication.tangential;
  if (constantsOf_ == list.generation && sameParams && pairConstants_.size() == list.pairs()) return;
  pairConstants_.resize(list.pairs());
  const long rows = long(list.rowStart.size()) - 1;
#pragma omp parallel for schedule(static)
  for (long li = 0; li < rows; ++li) {
    const std::size_t i = std::size_t(li);
    for (std::uint32_t k = list.rowStart[i]; k < list.rowStart[i + 1]; ++k) {
      const std::size_t j = list.partner[k];
      PairConstants& c = pairConstants_[k];
      c.dij = reducedDiameter(p.radius[i], p.radius[j]);
      c.lub = lubricationFactors(lubrication, p.radius[i], p.radius[j], c.dij);
      c.mEff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      c.invMEff = 1.0 / c.mEff;
    }
  }
  constantsOf_ = list.generation;
  constantsParams_ = lubrication;
}

bool ForceField::hasDampers() const {
  return withLubrication && implicitNormalLubrication && !dampers_.empty();
}

void ForceField::dampNormalLubrication(Particles& p, PairSums& sums, bool withSums) {
  if (!hasDampers()) return;
  int nThreads = 1;
#ifdef _OPENMP
  nThreads = omp_get_max_threads();
#endif
  if (withSums)  // the stress of the sweep needs what a sampled compute() kept
    for (const auto& segment : dampers_)
      for (const DamperSlab& d : segment)
        if (d.samples.size() != d.dampers.size())
          throw std::logic_error("ForceField: a sampled damper sweep needs a sampled compute() before it");
  std::vector<PairSums> part(withSums ? std::size_t(slabs_) : 0);
#pragma omp parallel num_threads(nThreads)
  sweepDampers(p, withSums ? &part : nullptr);
  for (const PairSums& s : part) sums += s;  // in slab order
}

void ForceField::sweepDampers(Particles& p, std::vector<PairSums>* part) {
  if (!hasDampers()) return;
  const double h = halfStep_;
  const int colours = slabs_ >= 2 ? 2 : 1;
  const bool withSums = part != nullptr;  // the caller checked that compute() kept the samples
  // Sums per slab, added in slab order: the same whichever thread did a slab.
  // The slabs of a colour are split in z order (static): a thread sweeps the
  // slabs of its own z range, where, the particles being numbered by
  // position, its rows built the dampers and its kicks move the particles, so
  // the dampers and velocities stay in its core's cache. (Handing the slabs
  // out dynamically was 1.2-1.5x slower on 2 threads here.)
  for (int c = 0; c < colours; ++c) {
    // slabs c, c + 2, ...: no particle in common (implicit barrier after each colour)
#pragma omp for schedule(static)
    for (int k = 0; k < slabs_ / colours; ++k) {
      const std::size_t slab = std::size_t(c + colours * k);
      PairSums* s = withSums ? &(*part)[slab] : nullptr;
      for (const std::vector<DamperSlab>& segment : dampers_) {  // threads' rows in order
        if (slab >= segment.size()) continue;
        const DamperSlab& slabDampers = segment[slab];
        for (std::size_t m = 0; m < slabDampers.dampers.size(); ++m) {
          const Damper& d = slabDampers.dampers[m];
          const double imi = p.invMass[d.i], imj = p.invMass[d.j];
          const double vn = (p.vx[d.i] - p.vx[d.j] - d.dvx) * d.n.x() +
                            (p.vy[d.i] - p.vy[d.j]) * d.n.y() + (p.vz[d.i] - p.vz[d.j]) * d.n.z();
          // relative normal acceleration by the explicit forces of the kick just made
          const double an = (fx[d.i] * imi - fx[d.j] * imj) * d.n.x() +
                            (fy[d.i] * imi - fy[d.j] * imj) * d.n.y() +
                            (fz[d.i] * imi - fz[d.j] * imj) * d.n.z();
          // v -> v exp(-y) + a h (phi1(y) - exp(-y)); J = impulse on i
          const double J = d.decayM * vn + d.gainM * an;
          const Vec3 Jn = J * d.n;
          p.vx[d.i] += Jn.x() * imi;
          p.vy[d.i] += Jn.y() * imi;
          p.vz[d.i] += Jn.z() * imi;
          p.vx[d.j] -= Jn.x() * imj;
          p.vy[d.j] -= Jn.y() * imj;
          p.vz[d.j] -= Jn.z() * imj;
          if (s) {
            const DamperSample& e = slabDampers.samples[m];
            // the kinetic energy the impulse took, per unit time
            s->lubricationDissipation -= J * (vn + 0.5 * J * (imi + imj)) / h;
            const Vec3 F = Jn / h;  // the half step's mean normal lubrication force on i
            s->fluidVirial += (e.r * d.n) * F.transpose();
            addRadial(s->lubRadial, d.n, F + e.tangential);
          }
        }
      }
    }
  }
}

namespace {
constexpr int kDamperNumbers = 8;
}

std::vector<double> ForceField::packDampers() const {
  std::vector<double> out{double(slabs_), halfStep_};
  for (int slab = 0; slab < slabs_; ++slab) {
    std::size_t count = 0;
    for (const auto& segment : dampers_)
      if (std::size_t(slab) < segment.size()) count += segment[std::size_t(slab)].dampers.size();
    out.push_back(double(count));
    for (const auto& segment : dampers_) {
      if (std::size_t(slab) >= segment.size()) continue;
      for (const Damper& d : segment[std::size_t(slab)].dampers) {
        const double v[kDamperNumbers] = {double(d.i), double(d.j), d.decayM, d.gainM, d.dvx,
                                          d.n.x(), d.n.y(), d.n.z()};
        out.insert(out.end(), v, v + kDamperNumbers);
      }
    }
  }
  return out;
}

void ForceField::unpackDampers(const std::vector<double>& packed) {
  // all into one thread's segment: the sweep visits a slab's segments in
  // order, so the concatenation is the same sequence
  dampers_.assign(1, {});
  if (packed.empty()) return;
  std::size_t k = 0;
  slabs_ = int(packed[k++]);
  halfStep_ = packed.at(k++);
  dampers_[0].assign(std::size_t(slabs_), {});
  for (int slab = 0; slab < slabs_; ++slab) {
    const std::size_t count = std::size_t(packed.at(k++));
    auto& list = dampers_[0][std::size_t(slab)].dampers;
    for (std::size_t m = 0; m < count; ++m, k += kDamperNumbers) {
      if (k + kDamperNumbers > packed.size()) throw std::runtime_error("damper list is truncated");
      const double* v = packed.data() + k;
      list.push_back({std::uint32_t(v[0]), std::uint32_t(v[1]), v[2], v[3], v[4], Vec3(v[5], v[6], v[7])});
    }
  }
}


}  // namespace demShear
