#include "graspack/grasp/oracle.hpp"

#include <cmath>

#include "strip_profile.hpp"

namespace graspack::grasp {

OracleResult exhaustive_grasp(const std::vector<vision::TruthObject>& objects, int target, const core::Gripper& gr,
                              const EvalParams& ep, const OracleParams& prm) {
  using namespace detail;
  OracleResult res;
  std::vector<std::vector<Pt>> loops;
  for (const auto& part : objects[static_cast<std::size_t>(target)].parts) {
    std::vector<Pt> l;
    for (const auto& p : part) l.push_back({p.x(), p.y()});
    loops.push_back(std::move(l));
  }
  const int H = std::max(1, static_cast<int>(std::lround(gr.jaw_length_mm / 2 / prm.bin_mm)));
  const int step = std::max(1, static_cast<int>(std::lround(prm.offset_step_mm / prm.bin_mm)));
  const int dirs = std::max(1, static_cast<int>(std::lround(180 / prm.step_deg)));
  const double slack = 2 * prm.bin_mm;  // a contact counted from whole bins is off by at most one bin at each end
  for (int i = 0; i < dirs; ++i) {
    const Dir d(CV_PI * i / dirs);
    const Profile pr = profile(loops, d, prm.bin_mm);
    const std::vector<double> top = window_max(pr.hi, H), bottom = window_min(pr.lo, H);
    for (int k = H; k + H <= pr.n; k += step) {
      const auto K = static_cast<std::size_t>(k);
      const double fhi = top[K], flo = bottom[K], width = fhi - flo;
      if (!std::isfinite(width) || width + 2 * prm.margin_mm > gr.max_opening_mm) continue;
      double lo[2] = {kInf, kInf}, hi[2] = {-kInf, -kInf};
      for (int j = k - H; j < k + H; ++j) {
        const auto J = static_cast<std::size_t>(j);
        if (pr.hi[J] >= fhi - ep.compliance_mm - prm.bin_mm) {
          lo[0] = std::min(lo[0], pr.v_at(j));
          hi[0] = std::max(hi[0], pr.v_at(j + 1));
        }
        if (pr.lo[J] <= flo + ep.compliance_mm + prm.bin_mm) {
          lo[1] = std::min(lo[1], pr.v_at(j));
          hi[1] = std::max(hi[1], pr.v_at(j + 1));
        }
      }
      if (std::min(hi[0] - lo[0], hi[1] - lo[1]) < ep.min_contact_mm - slack) continue;
      if (std::max({0.0, lo[0] - hi[1], lo[1] - hi[0]}) > gr.friction * width + slack) continue;
      Grasp g;
      const double uc = (fhi + flo) / 2, vc = pr.v_at(k);
      g.x_mm = uc * d.c - vc * d.s;
      g.y_mm = uc * d.s + vc * d.c;
      g.yaw = d.theta;
      g.width_mm = width;
      g.opening_mm = width + 2 * prm.margin_mm;
      if (res.judged >= prm.max_judged) return res;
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
