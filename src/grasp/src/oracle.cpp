#include "graspack/grasp/oracle.hpp"

#include <algorithm>
#include <cmath>

#include "strip_profile.hpp"

namespace graspack::grasp {

namespace {

struct Screened {
  double theta, uc, vc, width, margin;
};

/// Every (direction, jaw position) at the given resolution that passes the
/// screen, with its margin over the judge's thresholds as estimated from the
/// bins (larger = likelier to hold).
std::vector<Screened> screen(const std::vector<std::vector<detail::Pt>>& loops, const core::Gripper& gr, const EvalParams& ep,
                             double step_deg, double offset_step_mm, double bin_mm, double margin_mm) {
  using namespace detail;
  std::vector<Screened> out;
  const int H = std::max(1, static_cast<int>(std::lround(gr.jaw_length_mm / 2 / bin_mm)));
  const int step = std::max(1, static_cast<int>(std::lround(offset_step_mm / bin_mm)));
  const int dirs = std::max(1, static_cast<int>(std::lround(180 / step_deg)));
  const double slack = 2 * bin_mm;  // a contact counted from whole bins is off by at most one bin at each end
  Profile pr;
  std::vector<double> u, v, top, bottom, prefix, suffix;
  for (int i = 0; i < dirs; ++i) {
    const Dir d(CV_PI * i / dirs);
    build_profile(loops.data(), loops.size(), d, bin_mm, pr, u, v);
    window_max(pr.hi, H, top, prefix, suffix);
    window_min(pr.lo, H, bottom, prefix, suffix);
    for (int k = H; k + H <= pr.n; k += step) {
      const auto K = static_cast<std::size_t>(k);
      const double fhi = top[K], flo = bottom[K], width = fhi - flo;
      if (!std::isfinite(width) || width + 2 * margin_mm > gr.max_opening_mm) continue;
      double lo[2], hi[2];
      if (!contact_interval(pr, k - H, k + H, true, fhi, ep.compliance_mm + bin_mm, lo[0], hi[0]) ||
          !contact_interval(pr, k - H, k + H, false, flo, ep.compliance_mm + bin_mm, lo[1], hi[1]))
        continue;
      const double contact = std::min(hi[0] - lo[0], hi[1] - lo[1]);
      const double gap = std::max({0.0, lo[0] - hi[1], lo[1] - hi[0]});
      if (contact < ep.min_contact_mm - slack || gap > gr.friction * width + slack) continue;
      const double margin = std::min(contact - ep.min_contact_mm, gr.friction * width - gap);
      out.push_back({d.theta, (fhi + flo) / 2, pr.v_at(k), width, margin});
    }
  }
  return out;
}

}  // namespace

OracleResult exhaustive_grasp(const std::vector<vision::TruthObject>& objects, int target, const core::Gripper& gr,
                              const EvalParams& ep, const OracleParams& prm) {
  OracleResult res;
  std::vector<std::vector<detail::Pt>> loops;
  for (const auto& part : objects[static_cast<std::size_t>(target)].parts) {
    std::vector<detail::Pt> l;
    for (const auto& p : part) l.push_back({p.x(), p.y()});
    loops.push_back(std::move(l));
  }
  // A coarse look first (most objects admit many grasps), then every
  // direction and position at full resolution; each pass judges its
  // candidates in order of their estimated margin.
  struct Pass {
    double step_deg, offset_mm, bin_mm;
    int judged;
  };
  const Pass passes[] = {{4 * prm.step_deg, 4 * prm.offset_step_mm, 2 * prm.bin_mm, 16},
                         {prm.step_deg, prm.offset_step_mm, prm.bin_mm, prm.max_judged}};
  for (const Pass& pass : passes) {
    std::vector<Screened> cands = screen(loops, gr, ep, pass.step_deg, pass.offset_mm, pass.bin_mm, prm.margin_mm);
    const auto better = [](const Screened& a, const Screened& b) { return a.margin > b.margin; };
    const auto n = std::min<std::size_t>(cands.size(), static_cast<std::size_t>(std::max(0, pass.judged)));
    std::partial_sort(cands.begin(), cands.begin() + static_cast<std::ptrdiff_t>(n), cands.end(), better);
    for (std::size_t i = 0; i < n; ++i) {
      const Screened& c = cands[i];
      const detail::Dir d(c.theta);
      Grasp g;
      g.x_mm = c.uc * d.c - c.vc * d.s;
      g.y_mm = c.uc * d.s + c.vc * d.c;
      g.yaw = c.theta;
      g.width_mm = c.width;
      g.opening_mm = c.width + 2 * prm.margin_mm;
      ++res.judged;
      if (evaluate_grasp(g, objects, target, gr, ep).outcome == Outcome::success) {
        res.grasp = g;
        return res;
      }
    }
  }
  return res;
}

}  // namespace graspack::grasp
