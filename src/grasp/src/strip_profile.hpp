#pragma once
// The reach of an outline across a jaw strip, for every strip position at
// once: the outline projected on the jaw axis and binned, with sliding-window
// extremes over the bins. Shared by the antipodal planner (on the model) and
// the exhaustive search on the exact footprints (oracle.cpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace graspack::grasp::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Pt {
  double x = 0, y = 0;
};

/// The closing direction e_u = (c, s) and the jaw axis e_v = (-s, c).
struct Dir {
  double theta = 0, c = 1, s = 0;
  explicit Dir(double t) : theta(t), c(std::cos(t)), s(std::sin(t)) {}
  [[nodiscard]] double u(const Pt& p) const { return p.x * c + p.y * s; }
  [[nodiscard]] double v(const Pt& p) const { return -p.x * s + p.y * c; }
};

/// The outline's reach per bin along the jaw axis: the largest and smallest
/// u of the closed polyline over each bin of v (exact for the polyline: each
/// segment is cut at the bin boundaries).
struct Profile {
  double v0 = 0, b = 1;
  int n = 0;
  std::vector<double> hi, lo;
  [[nodiscard]] double v_at(int j) const { return v0 + j * b; }
};

/// The profile of `count` closed polylines (their union's reach, holes not
/// subtracted) in direction `d`, bins of `bin` along v with one empty bin of
/// padding at each end. `u` and `v` are scratch space.
inline void build_profile(const std::vector<Pt>* loops, std::size_t count, const Dir& d, double bin, Profile& pr,
                          std::vector<double>& u, std::vector<double>& v) {
  pr.b = bin;
  pr.n = 0;
  double vmin = kInf, vmax = -kInf;
  for (std::size_t l = 0; l < count; ++l)
    for (const Pt& p : loops[l]) {
      vmin = std::min(vmin, d.v(p));
      vmax = std::max(vmax, d.v(p));
    }
  if (!(vmax >= vmin)) return;
  pr.v0 = vmin - bin;
  pr.n = static_cast<int>(std::ceil((vmax - pr.v0) / bin)) + 2;
  pr.hi.assign(static_cast<std::size_t>(pr.n), -kInf);
  pr.lo.assign(static_cast<std::size_t>(pr.n), kInf);
  const auto put = [&pr](int j, double uu) {
    double& h = pr.hi[static_cast<std::size_t>(j)];
    double& l = pr.lo[static_cast<std::size_t>(j)];
    h = std::max(h, uu);
    l = std::min(l, uu);
  };
  const auto bin_of = [&pr](double vv) { return std::clamp(static_cast<int>((vv - pr.v0) / pr.b), 0, pr.n - 1); };
  for (std::size_t l = 0; l < count; ++l) {
    const std::vector<Pt>& P = loops[l];
    u.resize(P.size());
    v.resize(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {
      u[i] = d.u(P[i]);
      v[i] = d.v(P[i]);
    }
    for (std::size_t i = 0; i < P.size(); ++i) {
      const std::size_t k = i + 1 == P.size() ? 0 : i + 1;
      const int ja = bin_of(v[i]), jb = bin_of(v[k]);
      if (ja == jb) {
        put(ja, u[i]);
        put(ja, u[k]);
        continue;
      }
      // The segment crosses bin boundaries: each bin sees the part inside it.
      const int step = jb > ja ? 1 : -1;
      double uprev = u[i];
      for (int j = ja; j != jb; j += step) {
        const double edge = pr.v_at(step > 0 ? j + 1 : j);
        const double t = (edge - v[i]) / (v[k] - v[i]);
        const double ue = u[i] + t * (u[k] - u[i]);
        put(j, uprev);
        put(j, ue);
        put(j + step, ue);
        uprev = ue;
      }
      put(jb, u[k]);
    }
  }
}

/// For each k, the extreme (maximum when `Max`, else minimum) of
/// a[k - half .. k + half - 1], clamped to the array; -inf / +inf where the
/// window holds nothing. Van Herk / Gil-Werman: the array is cut into blocks
/// of the window's length, and every window is the suffix of one block and
/// the prefix of the next, so it costs three comparisons per element and no
/// data-dependent branches (a monotonic queue branches on every value, and
/// this runs twice per closing direction). `prefix` and `suffix` are
/// scratch space.
template <bool Max>
inline void window_extreme(const std::vector<double>& a, int half, std::vector<double>& out, std::vector<double>& prefix,
                           std::vector<double>& suffix) {
  const std::size_t n = a.size();
  const double none = Max ? -kInf : kInf;
  out.assign(n, none);
  if (n == 0 || half <= 0) return;
  const auto w = static_cast<std::size_t>(2 * half);
  // Padded so that every window's last index k + half - 1 is inside.
  const std::size_t padded = (n + static_cast<std::size_t>(half) + w - 1) / w * w;
  const auto better = [](double x, double y) { return Max ? std::max(x, y) : std::min(x, y); };
  prefix.resize(padded);
  suffix.resize(padded);
  for (std::size_t start = 0; start < padded; start += w) {  // block by block: no division per element
    double run = none;
    for (std::size_t i = start; i < start + w; ++i) prefix[i] = run = better(run, i < n ? a[i] : none);
    run = none;
    for (std::size_t i = start + w; i-- > start;) suffix[i] = run = better(run, i < n ? a[i] : none);
  }
  const auto h = static_cast<std::size_t>(half);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t last = k + h - 1;
    out[k] = k < h ? prefix[last] : better(suffix[k - h], prefix[last]);
  }
}
inline void window_max(const std::vector<double>& a, int half, std::vector<double>& out, std::vector<double>& prefix,
                       std::vector<double>& suffix) {
  window_extreme<true>(a, half, out, prefix, suffix);
}
inline void window_min(const std::vector<double>& a, int half, std::vector<double>& out, std::vector<double>& prefix,
                       std::vector<double>& suffix) {
  window_extreme<false>(a, half, out, prefix, suffix);
}
/// The contact interval on one side of a jaw strip: the bins of [k0, k1)
/// whose reach lies within `band` of the face (hi side: reach >= face -
/// band; lo side: reach <= face + band), from the first such bin's start to
/// the last one's end. Scans in from both ends, so a contact that runs the
/// whole strip costs two bins. Returns false when no bin is in contact.
inline bool contact_interval(const Profile& pr, int k0, int k1, bool hi_side, double face, double band, double& v_lo,
                             double& v_hi) {
  const auto in = [&](int j) {
    const auto J = static_cast<std::size_t>(j);
    return hi_side ? pr.hi[J] >= face - band : pr.lo[J] <= face + band;
  };
  int a = k0;
  while (a < k1 && !in(a)) ++a;
  if (a == k1) return false;
  int b = k1 - 1;
  while (b > a && !in(b)) --b;
  v_lo = pr.v_at(a);
  v_hi = pr.v_at(b + 1);
  return true;
}

}  // namespace graspack::grasp::detail
