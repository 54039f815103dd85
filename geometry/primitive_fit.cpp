#include "geometry/primitive_fit.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "geometry/contact_grid.h"
#include "geometry/oriented_box.h"

namespace shelfplan {

namespace {

// ---------- small helpers ----------

PrimitiveFit failed_fit(const std::string& message) {
  PrimitiveFit f;
  f.message = message;
  return f;
}

template <typename V>
V even_subsample(const V& v, size_t max) {
  if (v.size() <= max || max == 0) return v;
  V out;
  out.reserve(max);
  const double step = static_cast<double>(v.size()) / max;
  for (size_t i = 0; i < max; ++i) out.push_back(v[static_cast<size_t>(i * step)]);
  return out;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Robust extents of the points along the columns of R: centre (world) and full size.
void extents_along(const std::vector<Eigen::Vector3d>& pts, const Eigen::Matrix3d& R, double q,
                   Eigen::Vector3d* center, Eigen::Vector3d* size) {
  Eigen::Vector3d lo, hi;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> proj(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) proj[i] = R.col(a).dot(pts[i]);
    lo[a] = quantile(proj, q);
    hi[a] = quantile(proj, 1 - q);
  }
  *size = hi - lo;
  *center = R * (0.5 * (lo + hi));
}

Eigen::Matrix3d proper_frame(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2_guess) {
  Eigen::Vector3d x = a1.normalized();
  Eigen::Vector3d y = a2_guess - a2_guess.dot(x) * x;
  if (y.norm() < 1e-9) y = x.unitOrthogonal();
  y.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return R;
}

// Dominant direction among unit vectors (sign-free): the candidate with the most vectors
// within `cos_tol`, refined as the principal eigenvector of its members' scatter.
bool dominant_direction(const std::vector<Eigen::Vector3d>& dirs, double cos_tol,
                        Eigen::Vector3d* out, size_t* members) {
  if (dirs.empty()) return false;
  const size_t step = std::max<size_t>(1, dirs.size() / 150);
  size_t best_count = 0;
  Eigen::Vector3d best = dirs[0];
  for (size_t i = 0; i < dirs.size(); i += step) {
    size_t count = 0;
    for (const auto& d : dirs) count += std::abs(d.dot(dirs[i])) > cos_tol;
    if (count > best_count) best_count = count, best = dirs[i];
  }
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const auto& d : dirs)
    if (std::abs(d.dot(best)) > cos_tol) S += d * d.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  *out = es.eigenvectors().col(2);
  *members = best_count;
  return true;
}

// ---------- Ceres residuals ----------

// Signed distance of a point (object frame) to a box with half extents h.
template <typename T>
T box_sdf(const T x[3], const T h[3]) {
  T q[3];
  for (int i = 0; i < 3; ++i) q[i] = (x[i] < T(0) ? -x[i] : x[i]) - h[i];
  T outside_sq = T(0);
  bool any_outside = false;
  for (int i = 0; i < 3; ++i)
    if (q[i] > T(0)) outside_sq += q[i] * q[i], any_outside = true;
  if (any_outside) return sqrt(outside_sq);
  T m = q[0];
  if (q[1] > m) m = q[1];
  if (q[2] > m) m = q[2];
  return m;
}

template <typename T>
T cylinder_sdf(T radial, T z_abs, T r, T hh) {
  const T a = radial - r, b = z_abs - hh;
  if (a > T(0) && b > T(0)) return sqrt(a * a + b * b);
  if (a > T(0)) return a;
  if (b > T(0)) return b;
  return a > b ? a : b;
}

// sign(r) * sqrt(rho(r^2)) with Cauchy rho(s) = b^2 log(1 + s / b^2): squared, these sum to
// the robust cost, so one residual block can hold every point (a block per point costs more
// in Ceres' bookkeeping than the residual itself).
template <typename T>
T robustify(T r, double b) {
  const T rho = T(b * b) * log(T(1) + r * r / T(b * b));
  const T root = sqrt(rho + T(1e-30));
  return r < T(0) ? -root : root;
}

struct CuboidPointsResidual {
  const std::vector<Eigen::Vector3d>* pts;
  double scale;
  template <typename T>
  bool operator()(const T* q, const T* t, const T* h, T* r) const {
    // q in Eigen order (x, y, z, w); x_obj = R^T (p - t).
    Eigen::Map<const Eigen::Quaternion<T>> quat(q);
    const Eigen::Matrix<T, 3, 3> Rt = quat.toRotationMatrix().transpose();
    for (size_t i = 0; i < pts->size(); ++i) {
      const Eigen::Vector3d& p = (*pts)[i];
      const Eigen::Matrix<T, 3, 1> d(T(p.x()) - t[0], T(p.y()) - t[1], T(p.z()) - t[2]);
      const Eigen::Matrix<T, 3, 1> x = Rt * d;
      const T xs[3] = {x[0], x[1], x[2]};
      r[i] = robustify(box_sdf(xs, h), scale);
    }
    return true;
  }
};

struct CuboidPlaneResidual {
  Eigen::Vector3d n;
  double offset, weight;
  template <typename T>
  bool operator()(const T* q, const T* t, const T* h, T* r) const {
    Eigen::Map<const Eigen::Quaternion<T>> quat(q);
    const Eigen::Matrix<T, 3, 1> d = quat.conjugate() * n.cast<T>();
    T support = T(0);
    for (int i = 0; i < 3; ++i) support += (d[i] < T(0) ? -d[i] : d[i]) * h[i];
    const T dist = T(n.x()) * t[0] + T(n.y()) * t[1] + T(n.z()) * t[2] - T(offset);
    const T pen = support - dist;
    r[0] = pen > T(0) ? T(weight) * pen : T(0);
    return true;
  }
};

struct SizePrior {
  int dims;
  double target[3], weight;
  template <typename T>
  bool operator()(const T* h, T* r) const {
    for (int i = 0; i < dims; ++i) r[i] = T(weight) * (h[i] - T(target[i]));
    return true;
  }
};

struct CylinderPointsResidual {
  const std::vector<Eigen::Vector3d>* pts;
  double scale;
  template <typename T>
  bool operator()(const T* a, const T* t, const T* dims, T* r) const {
    for (size_t i = 0; i < pts->size(); ++i) {
      const Eigen::Vector3d& p = (*pts)[i];
      const T x[3] = {T(p.x()) - t[0], T(p.y()) - t[1], T(p.z()) - t[2]};
      const T z = a[0] * x[0] + a[1] * x[1] + a[2] * x[2];
      T rad_sq = T(0);
      for (int k = 0; k < 3; ++k) rad_sq += (x[k] - z * a[k]) * (x[k] - z * a[k]);
      const T radial = sqrt(rad_sq + T(1e-14));
      r[i] = robustify(cylinder_sdf(radial, z < T(0) ? -z : z, dims[0], dims[1]), scale);
    }
    return true;
  }
};

struct CylinderPlaneResidual {
  Eigen::Vector3d n;
  double offset, weight;
  template <typename T>
  bool operator()(const T* a, const T* t, const T* dims, T* r) const {
    const T c = a[0] * T(n.x()) + a[1] * T(n.y()) + a[2] * T(n.z());
    T s2 = T(1) - c * c;
    if (s2 < T(0)) s2 = T(0);
    const T support = dims[0] * sqrt(s2 + T(1e-12)) + dims[1] * (c < T(0) ? -c : c);
    const T dist = T(n.x()) * t[0] + T(n.y()) * t[1] + T(n.z()) * t[2] - T(offset);
    const T pen = support - dist;
    r[0] = pen > T(0) ? T(weight) * pen : T(0);
    return true;
  }
};

// The same point residuals with hand-written derivatives (FitOptions::analytic_derivatives).
// AutoDiff carries an 8- or 10-wide dual number through every operation of every point, which
// made these two cost functions most of the fits' instructions. The formulas are the exact
// derivatives of the templated residuals above, branch by branch (tested against them).

// d robustify(s) / ds = |s| / ((1 + s^2 / b^2) * robustify's root).
inline double robustify_value(double s, double b, double* slope) {
  const double rho = b * b * std::log1p(s * s / (b * b));
  const double root = std::sqrt(rho + 1e-30);
  *slope = std::abs(s) / ((1 + s * s / (b * b)) * root);
  return s < 0 ? -root : root;
}

class CuboidPointsCost : public ceres::CostFunction {
 public:
  CuboidPointsCost(const std::vector<Eigen::Vector3d>* pts, double scale)
      : pts_(pts), scale_(scale) {
    set_num_residuals(static_cast<int>(pts->size()));
    *mutable_parameter_block_sizes() = {4, 3, 3};
  }
  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    const double* q = params[0];
    const Eigen::Vector3d t(params[1][0], params[1][1], params[1][2]);
    const double* h = params[2];
    // R(q) as Eigen's toRotationMatrix computes it (no normalisation), with its derivative
    // in each quaternion entry: one 4-wide dual evaluation per call, not per point.
    using J4 = ceres::Jet<double, 4>;
    Eigen::Quaternion<J4> qj(J4(q[3], 3), J4(q[0], 0), J4(q[1], 1), J4(q[2], 2));
    const Eigen::Matrix<J4, 3, 3> Rj = qj.toRotationMatrix();
    Eigen::Matrix3d R;
    Eigen::Matrix3d dRt[4];  // d(R^T)/dq_k
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        R(i, j) = Rj(i, j).a;
        for (int k = 0; k < 4; ++k) dRt[k](j, i) = Rj(i, j).v[k];
      }
    const Eigen::Matrix3d Rt = R.transpose();
    for (size_t n = 0; n < pts_->size(); ++n) {
      const Eigen::Vector3d d = (*pts_)[n] - t;
      const Eigen::Vector3d x = Rt * d;
      // Signed distance to the box and its gradient in the object frame (ds/dx) and in h.
      Eigen::Vector3d qd, sgn;
      for (int i = 0; i < 3; ++i) {
        sgn[i] = x[i] < 0 ? -1 : 1;
        qd[i] = std::abs(x[i]) - h[i];
      }
      Eigen::Vector3d ds_dq = Eigen::Vector3d::Zero();  // ds / d qd_i
      double sd = 0, outside_sq = 0;
      for (int i = 0; i < 3; ++i)
        if (qd[i] > 0) outside_sq += qd[i] * qd[i];
      if (outside_sq > 0) {
        sd = std::sqrt(outside_sq);
        for (int i = 0; i < 3; ++i)
          if (qd[i] > 0) ds_dq[i] = qd[i] / sd;
      } else {
        int m = 0;
        if (qd[1] > qd[m]) m = 1;
        if (qd[2] > qd[m]) m = 2;
        sd = qd[m];
        ds_dq[m] = 1;
      }
      double slope = 0;
      residuals[n] = robustify_value(sd, scale_, &slope);
      if (!jacobians) continue;
      const Eigen::Vector3d ds_dx = ds_dq.cwiseProduct(sgn);
      if (jacobians[0])
        for (int k = 0; k < 4; ++k) jacobians[0][4 * n + k] = slope * ds_dx.dot(dRt[k] * d);
      if (jacobians[1]) {
        const Eigen::Vector3d g = -slope * (R * ds_dx);
        for (int j = 0; j < 3; ++j) jacobians[1][3 * n + j] = g[j];
      }
      if (jacobians[2])
        for (int i = 0; i < 3; ++i) jacobians[2][3 * n + i] = -slope * ds_dq[i];
    }
    return true;
  }

 private:
  const std::vector<Eigen::Vector3d>* pts_;
  double scale_;
};

class CylinderPointsCost : public ceres::CostFunction {
 public:
  CylinderPointsCost(const std::vector<Eigen::Vector3d>* pts, double scale)
      : pts_(pts), scale_(scale) {
    set_num_residuals(static_cast<int>(pts->size()));
    *mutable_parameter_block_sizes() = {3, 3, 2};
  }
  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    const Eigen::Vector3d a(params[0][0], params[0][1], params[0][2]);
    const Eigen::Vector3d t(params[1][0], params[1][1], params[1][2]);
    const double r = params[2][0], hh = params[2][1];
    for (size_t n = 0; n < pts_->size(); ++n) {
      const Eigen::Vector3d x = (*pts_)[n] - t;
      const double z = a.dot(x);
      const Eigen::Vector3d w = x - z * a;
      const double radial = std::sqrt(w.squaredNorm() + 1e-14);
      const double sz = z < 0 ? -1 : 1;
      const double A = radial - r, B = sz * z - hh;
      // s and its partial derivatives in A and B.
      double sd = 0, dA = 0, dB = 0;
      if (A > 0 && B > 0) {
        sd = std::sqrt(A * A + B * B);
        dA = A / sd;
        dB = B / sd;
      } else if (A > 0) {
        sd = A, dA = 1;
      } else if (B > 0) {
        sd = B, dB = 1;
      } else if (A > B) {
        sd = A, dA = 1;
      } else {
        sd = B, dB = 1;
      }
      double slope = 0;
      residuals[n] = robustify_value(sd, scale_, &slope);
      if (!jacobians) continue;
      const Eigen::Vector3d wn = w / radial;
      const double wa = wn.dot(a);
      // d radial / da = -(wn.a) x - z wn; d|z|/da = sz x.
      // d radial / dt = -wn + (wn.a) a;   d|z|/dt = -sz a.
      if (jacobians[0]) {
        const Eigen::Vector3d g = slope * (dA * (-wa * x - z * wn) + dB * sz * x);
        for (int j = 0; j < 3; ++j) jacobians[0][3 * n + j] = g[j];
      }
      if (jacobians[1]) {
        const Eigen::Vector3d g = slope * (dA * (-wn + wa * a) - dB * sz * a);
        for (int j = 0; j < 3; ++j) jacobians[1][3 * n + j] = g[j];
      }
      if (jacobians[2]) {
        jacobians[2][2 * n + 0] = -slope * dA;
        jacobians[2][2 * n + 1] = -slope * dB;
      }
    }
    return true;
  }

 private:
  const std::vector<Eigen::Vector3d>* pts_;
  double scale_;
};

template <typename Residual>
struct AnalyticCost;
template <>
struct AnalyticCost<CuboidPointsResidual> {
  using type = CuboidPointsCost;
};
template <>
struct AnalyticCost<CylinderPointsResidual> {
  using type = CylinderPointsCost;
};

ceres::Solver::Options solver_options(int iterations) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.function_tolerance = 1e-9;
  so.parameter_tolerance = 1e-9;
  return so;
}

// The Ceres problem both shapes share: robust point residuals, one penalty per support plane
// (the shape may not cross it), a weak prior on the initial size, bounded sizes. `rot` is the
// orientation block (quaternion or axis, with its manifold), `t` the centre, `dims` the sizes.
template <typename PointsResidual, typename PlaneResidual, int kRot, int kDims>
void solve_shape(const std::vector<Eigen::Vector3d>& pts, const std::vector<Plane>& planes,
                 const FitOptions& o, int iterations, ceres::Manifold* manifold, double* rot,
                 double* t, double* dims, PrimitiveFit* fit) {
  const double lo = 0.5 * o.min_dimension, hi = 0.5 * o.max_dimension;
  for (int i = 0; i < kDims; ++i) dims[i] = std::clamp(dims[i], lo, hi);
  ceres::Problem problem;
  ceres::CostFunction* points_cost =
      o.analytic_derivatives
          ? static_cast<ceres::CostFunction*>(
                new typename AnalyticCost<PointsResidual>::type(&pts, o.robust_scale))
          : new ceres::AutoDiffCostFunction<PointsResidual, ceres::DYNAMIC, kRot, 3, kDims>(
                new PointsResidual{&pts, o.robust_scale}, static_cast<int>(pts.size()));
  problem.AddResidualBlock(points_cost, nullptr, rot, t, dims);
  const double w_plane = o.plane_weight * std::sqrt(static_cast<double>(pts.size()));
  for (const auto& pl : planes)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PlaneResidual, 1, kRot, 3, kDims>(
                                 new PlaneResidual{pl.normal, pl.offset, w_plane}),
                             nullptr, rot, t, dims);
  SizePrior prior{kDims, {0, 0, 0}, o.size_prior_weight};
  for (int i = 0; i < kDims; ++i) prior.target[i] = dims[i];
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<SizePrior, kDims, kDims>(new SizePrior(prior)), nullptr,
      dims);
  problem.SetManifold(rot, manifold);
  for (int i = 0; i < kDims; ++i) {
    problem.SetParameterLowerBound(dims, i, lo);
    problem.SetParameterUpperBound(dims, i, hi);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(iterations), &problem, &summary);
  fit->valid = summary.IsSolutionUsable();
  if (!fit->valid) fit->message = "Ceres: " + summary.message;
  fit->iterations = static_cast<int>(summary.iterations.size());
}

// Refines a cuboid from (R, centre, size).
PrimitiveFit refine_cuboid(const std::vector<Eigen::Vector3d>& pts,
                           const std::vector<Plane>& planes, const Eigen::Matrix3d& R0,
                           const Eigen::Vector3d& c0, const Eigen::Vector3d& s0,
                           const FitOptions& o, int iterations) {
  Eigen::Quaterniond q0(R0);
  double q[4] = {q0.x(), q0.y(), q0.z(), q0.w()};
  double t[3] = {c0.x(), c0.y(), c0.z()};
  double h[3] = {0.5 * s0[0], 0.5 * s0[1], 0.5 * s0[2]};
  PrimitiveFit fit;
  solve_shape<CuboidPointsResidual, CuboidPlaneResidual, 4, 3>(
      pts, planes, o, iterations, new ceres::EigenQuaternionManifold, q, t, h, &fit);
  fit.primitive = Primitive::cuboid(2 * h[0], 2 * h[1], 2 * h[2]);
  fit.pose = Pose::Identity();
  fit.pose.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  fit.pose.translation() << t[0], t[1], t[2];
  return fit;
}

PrimitiveFit refine_cylinder(const std::vector<Eigen::Vector3d>& pts,
                             const std::vector<Plane>& planes, const Eigen::Vector3d& axis0,
                             const Eigen::Vector3d& c0, double r0, double height0,
                             const FitOptions& o, int iterations) {
  double a[3] = {axis0.x(), axis0.y(), axis0.z()};
  double t[3] = {c0.x(), c0.y(), c0.z()};
  double dims[2] = {r0, 0.5 * height0};
  PrimitiveFit fit;
  solve_shape<CylinderPointsResidual, CylinderPlaneResidual, 3, 2>(
      pts, planes, o, iterations, new ceres::SphereManifold<3>, a, t, dims, &fit);
  fit.primitive = Primitive::cylinder(dims[0], 2 * dims[1]);
  const Eigen::Vector3d axis = Eigen::Vector3d(a[0], a[1], a[2]).normalized();
  fit.pose = Pose::Identity();
  fit.pose.linear().col(2) = axis;
  fit.pose.linear().col(0) = axis.unitOrthogonal();
  fit.pose.linear().col(1) = axis.cross(fit.pose.linear().col(0));
  fit.pose.translation() << t[0], t[1], t[2];
  return fit;
}

// Extent of the points along a cylinder axis and the centre on it, given a point on the axis.
void cylinder_extent(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& axis,
                     const Eigen::Vector3d& on_axis, double q, Eigen::Vector3d* center,
                     double* height) {
  std::vector<double> proj(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) proj[i] = axis.dot(pts[i] - on_axis);
  const double lo = quantile(proj, q), hi = quantile(proj, 1 - q);
  *height = hi - lo;
  *center = on_axis + 0.5 * (lo + hi) * axis;
}

}  // namespace

void score_fit(const std::vector<Eigen::Vector3d>& points, PrimitiveFit* fit) {
  if (points.empty()) return;
  std::vector<double> d(points.size());
  const Pose inv = fit->pose.inverse();
  for (size_t i = 0; i < points.size(); ++i)
    d[i] = std::abs(surface_signed_distance(fit->primitive, inv * points[i]));
  std::sort(d.begin(), d.end());
  fit->median_distance = d[d.size() / 2];
  const size_t keep = std::max<size_t>(1, static_cast<size_t>(0.9 * d.size()));
  double ss = 0;
  for (size_t i = 0; i < keep; ++i) ss += d[i] * d[i];
  fit->trimmed_rms = std::sqrt(ss / keep);
}

namespace {

// The reference's cuboid axes: the two largest normal clusters (sign-free), orthogonalised.
// With one face in view the second direction is the points' in-plane principal axis.
bool normal_cluster_frame(const std::vector<Eigen::Vector3d>& pts,
                          const std::vector<Eigen::Vector3d>& normals, double cos_tol,
                          Eigen::Matrix3d* R, const char** how) {
  Eigen::Vector3d a1, a2;
  size_t m1 = 0, m2 = 0;
  if (!dominant_direction(normals, cos_tol, &a1, &m1)) return false;
  std::vector<Eigen::Vector3d> rest;
  for (const auto& n : normals)
    if (std::abs(n.dot(a1)) < 0.5) rest.push_back(n);  // at least 60 degrees from a1
  if (rest.size() >= 5 && dominant_direction(rest, cos_tol, &a2, &m2)) {
    *R = proper_frame(a1, a2);
    *how = "normal_clusters";
    return true;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p / static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d d = (p - mean) - (p - mean).dot(a1) * a1;
    C += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  *R = proper_frame(a1, es.eigenvectors().col(2));
  *how = "normal_cluster+pca";
  return true;
}

}  // namespace

PrimitiveFit fit_cuboid(const std::vector<Eigen::Vector3d>& points_in,
                        const std::vector<Eigen::Vector3d>& normals_in,
                        const std::vector<Plane>& planes, const FitOptions& o) {
  if (points_in.size() < 10) return failed_fit("fewer than 10 object points");
  const auto pts = even_subsample(points_in, o.max_points);
  const auto normals = even_subsample(normals_in, o.max_points);
  auto run = [&](const Eigen::Matrix3d& R0, const char* name) {
    Eigen::Vector3d c, s;
    extents_along(pts, R0, o.extent_quantile, &c, &s);
    PrimitiveFit fit = refine_cuboid(pts, planes, R0, c, s, o, o.max_iterations);
    if (!fit.valid) return fit;
    // Extents again along the refined axes: the surface residuals fix the directions, the
    // projections fix the faces that only their edges constrain.
    extents_along(pts, fit.pose.linear(), o.extent_quantile, &c, &s);
    fit = refine_cuboid(pts, planes, fit.pose.linear(), c, s, o, o.max_iterations / 2);
    if (!fit.valid) return fit;
    score_fit(points_in, &fit);
    fit.initialisation = name;
    return fit;
  };
  PrimitiveFit best = failed_fit("no cuboid fit converged");
  Eigen::Matrix3d R;
  const char* how = "";
  if (normal_cluster_frame(pts, normals, std::cos(o.cluster_angle_deg * M_PI / 180), &R, &how))
    best = run(R, how);
  // The CGAL box of the points when the normals gave nothing usable.
  if (!best.valid || best.trimmed_rms > o.fallback_rms) {
    PrimitiveFit f = run(oriented_bounding_box(pts).pose.linear(), "obb");
    if (f.valid && (!best.valid || f.trimmed_rms < best.trimmed_rms)) best = f;
  }
  return best;
}

PrimitiveFit fit_cylinder(const std::vector<Eigen::Vector3d>& points_in,
                          const std::vector<Eigen::Vector3d>& normals_in,
                          const std::vector<Plane>& planes, const FitOptions& o) {
  if (points_in.size() < 10) return failed_fit("fewer than 10 object points");
  const auto pts = even_subsample(points_in, o.max_points);
  const auto normals = even_subsample(normals_in, o.max_points);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p / static_cast<double>(pts.size());
  struct Init {
    Eigen::Vector3d axis, center;
    double radius, height;
    const char* name;
  };
  std::vector<Init> inits;
  // (1) The reference's rotated-box test: the candidate axes are those of the object's box
  // (here the normal-cluster box, CGAL's when that fails); rotating the cloud 90 degrees
  // about the true axis gives the smallest box of both clouds. The box of both keeps the
  // candidate as one axis and is CGAL's minimum-area rectangle across it.
  Eigen::Matrix3d R;
  const char* how = "";
  if (!normal_cluster_frame(pts, normals, std::cos(o.cluster_angle_deg * M_PI / 180), &R, &how))
    R = oriented_bounding_box(pts).pose.linear();
  // Every candidate with its box volume; the two smallest are refined (a can about as tall
  // as it is wide gives similar volumes, and the second is then often the right one).
  std::vector<std::pair<double, Init>> ranked;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = R.col(k);
    const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
    std::vector<Eigen::Vector2d> across;
    across.reserve(2 * pts.size());
    double lo = 1e300, hi = -1e300;
    for (const auto& p : pts) {
      const Eigen::Vector3d d = p - mean;
      const Eigen::Vector2d w(d.dot(u), d.dot(v));
      across.push_back(w);
      across.emplace_back(-w.y(), w.x());  // rotated by 90 degrees about the axis
      lo = std::min(lo, d.dot(axis));
      hi = std::max(hi, d.dot(axis));
    }
    Eigen::Vector2d size, center, dir;
    if (!min_area_rectangle(across, &size, &center, &dir)) continue;
    ranked.push_back({size.x() * size.y() * (hi - lo),
                      {axis, mean + center.x() * u + center.y() * v + 0.5 * (lo + hi) * axis,
                       0.25 * (size.x() + size.y()), hi - lo, "rotated_box"}});
  }
  std::sort(ranked.begin(), ranked.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t k = 0; k < ranked.size() && k < 2; ++k) {
    ranked[k].second.name = k == 0 ? "rotated_box" : "rotated_box_2nd";
    inits.push_back(ranked[k].second);
  }
  PrimitiveFit best = failed_fit("no cylinder fit converged");
  for (const Init& init : inits) {
    Eigen::Vector3d c;
    double height;
    // For a partial view the axis line starts on the camera side of the true axis; the
    // surface residuals move it.
    cylinder_extent(pts, init.axis, init.center, o.extent_quantile, &c, &height);
    PrimitiveFit fit =
        refine_cylinder(pts, planes, init.axis, c, init.radius, height, o, o.max_iterations);
    if (!fit.valid) continue;
    const Eigen::Vector3d axis = fit.pose.linear().col(2);
    cylinder_extent(pts, axis, fit.pose.translation(), o.extent_quantile, &c, &height);
    fit = refine_cylinder(pts, planes, axis, c, fit.primitive.radius(), height, o,
                          o.max_iterations / 2);
    if (!fit.valid) continue;
    score_fit(points_in, &fit);
    fit.initialisation = init.name;
    if (!best.valid || fit.trimmed_rms < best.trimmed_rms) best = fit;
  }
  return best;
}

void canonicalise_fit(PrimitiveFit* fit, const Eigen::Vector3d& up,
                      const Eigen::Vector3d& forward) {
  const Eigen::Matrix3d R = fit->pose.linear();
  if (fit->primitive.type == PrimitiveType::kCylinder) {
    Eigen::Vector3d z = R.col(2);
    if (z.dot(up) < 0) z = -z;
    Eigen::Vector3d x = forward - forward.dot(z) * z;
    if (x.norm() < 1e-6) x = up - up.dot(z) * z;
    if (x.norm() < 1e-6) x = z.unitOrthogonal();
    x.normalize();
    fit->pose.linear().col(0) = x;
    fit->pose.linear().col(1) = z.cross(x);
    fit->pose.linear().col(2) = z;
    return;
  }
  // z: the axis closest to up, pointing up; x: of the other two the closer to forward.
  int iz = 0;
  (R.transpose() * up).cwiseAbs().maxCoeff(&iz);
  int ix = (iz + 1) % 3, iy = (iz + 2) % 3;
  if (std::abs(R.col(iy).dot(forward)) > std::abs(R.col(ix).dot(forward))) std::swap(ix, iy);
  Eigen::Vector3d z = R.col(iz), x = R.col(ix);
  if (z.dot(up) < 0) z = -z;
  if (x.dot(forward) < 0) x = -x;
  Eigen::Matrix3d Rn;
  Rn.col(0) = x;
  Rn.col(1) = z.cross(x);
  Rn.col(2) = z;
  const Eigen::Vector3d s = fit->primitive.size;
  fit->primitive.size = Eigen::Vector3d(s[ix], s[iy], s[iz]);
  fit->pose.linear() = Rn;
}

}  // namespace shelfplan
