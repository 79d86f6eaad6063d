#include "optimization/grasp/grasp_ik.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/fingertip.h"

namespace t2m::optimization {
namespace {

// Residuals of one finger: the shared grasp residual (centre − target,
// w·(end − target)) and λ·(q − q_start), on the scratch data's kinematics.
class FingerCost : public ceres::CostFunction {
 public:
  FingerCost(const sim::Scene& scene, mjData* scratch, sim::Finger finger,
             const FingerTarget& target, const std::vector<double>& start,
             double end_weight, double regularization)
      : scene_(scene),
        data_(scratch),
        joints_(sim::FingerJoints(finger)),
        points_(sim::PadPoints(scene, finger, target, end_weight)),
        start_(start),
        regularization_(regularization),
        jacp_(3 * scene.model()->nv) {
    set_num_residuals(6 + static_cast<int>(joints_.size()));
    mutable_parameter_block_sizes()->push_back(
        static_cast<int>(joints_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const mjModel* m = scene_.model();
    const sim::SceneIndex& index = scene_.index();
    const int n = static_cast<int>(joints_.size());
    for (int c = 0; c < n; ++c)
      data_->qpos[index.joint_qpos[joints_[c]]] = parameters[0][c];
    mj_kinematics(m, data_);
    mj_comPos(m, data_);
    double* jacobian = jacobians && jacobians[0] ? jacobians[0] : nullptr;
    sim::SiteResidual(scene_, data_, joints_, points_, residuals, jacobian,
                      jacp_.data());
    for (int c = 0; c < n; ++c) {
      residuals[6 + c] = regularization_ * (parameters[0][c] - start_[c]);
      if (jacobian)
        for (int c2 = 0; c2 < n; ++c2)
          jacobian[(6 + c) * n + c2] = c == c2 ? regularization_ : 0.0;
    }
    return true;
  }

 private:
  const sim::Scene& scene_;
  mjData* data_;
  std::vector<int> joints_;
  std::vector<sim::IkPoint> points_;
  std::vector<double> start_;
  double regularization_;
  mutable std::vector<mjtNum> jacp_;
};

// One bounded Levenberg–Marquardt solve of one finger; returns iterations.
int SolveFinger(const sim::Scene& scene, mjData* scratch, sim::Finger finger,
                const FingerTarget& target, double end_weight,
                const GraspIkParams& params, std::vector<double>& q) {
  const std::vector<int> joints = sim::FingerJoints(finger);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new FingerCost(scene, scratch, finger, target, q,
                                          end_weight, params.regularization),
                           nullptr, q.data());
  for (size_t c = 0; c < joints.size(); ++c) {
    problem.SetParameterLowerBound(q.data(), c,
                                   sim::kHandJoints[joints[c]].lower);
    problem.SetParameterUpperBound(q.data(), c,
                                   sim::kHandJoints[joints[c]].upper);
  }
  ceres::Solver::Options options;
  options.max_num_iterations = params.max_iterations;
  options.linear_solver_type = ceres::DENSE_QR;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return static_cast<int>(summary.iterations.size());
}

}  // namespace

GraspTargets RimGraspTargets(
    const sim::Scene& scene,
    const std::array<double, sim::kNumFingers>& rim_angles, double lid_angle,
    const GraspIkParams& params) {
  const sim::SceneParams& p = scene.params();
  const double z = p.bottle_height + params.height_fraction * p.lid.height;
  GraspTargets targets;
  for (int f = 0; f < sim::kNumFingers; ++f) {
    const RimContact rim =
        RimContactAt(scene.profile(), rim_angles[f],
                     common::kFingertipRadius + params.squeeze);
    const Vec2 xy = Rotate(lid_angle, rim.point);
    targets[f] = sim::FlatPadTarget({xy[0], xy[1], z});
  }
  return targets;
}

GraspIkResult SolveGraspIk(const sim::Scene& scene, mjData* scratch,
                           const GraspTargets& targets,
                           const sim::JointValues& start,
                           const GraspIkParams& params) {
  const sim::SceneIndex& index = scene.index();
  GraspIkResult result;
  result.q = start;
  result.converged = true;
  mju_copy(scratch->qpos, scene.model()->qpos0, scene.model()->nq);
  for (int f = 0; f < sim::kNumFingers; ++f) {
    const FingerTarget& target = targets[f];
    if (!target.active) continue;
    const auto finger = static_cast<sim::Finger>(f);
    const std::vector<int> joints = sim::FingerJoints(finger);
    std::vector<double> best;
    double best_error = 1e300;
    const int starts = params.approach ? std::size(sim::kApproaches) : 1;
    for (int a = 0; a < starts && best_error > params.tolerance; ++a) {
      std::vector<double> q;
      for (int j : joints) q.push_back(start[j]);
      if (params.approach) {
        // From outside and above the rim, so that the finger wraps over it
        // rather than through the lid; then the pad flat; then exactly.
        const double radial = std::hypot(target.center[0], target.center[1]);
        sim::Vec3 center = target.center;
        for (int i = 0; i < 2; ++i)
          center[i] += sim::kApproaches[a][0] * target.center[i] / radial;
        center[2] += sim::kApproaches[a][1];
        const FingerTarget approach = sim::FlatPadTarget(center);
        result.iterations += SolveFinger(scene, scratch, finger, approach,
                                         params.orientation_weight, params, q);
      }
      result.iterations += SolveFinger(scene, scratch, finger, target,
                                       params.orientation_weight, params, q);
      result.iterations +=
          SolveFinger(scene, scratch, finger, target, 0.0, params, q);
      // Error at the final pose (the last evaluation may be a trial step).
      for (size_t c = 0; c < joints.size(); ++c)
        scratch->qpos[index.joint_qpos[joints[c]]] = q[c];
      mj_kinematics(scene.model(), scratch);
      const mjtNum* pos = scratch->site_xpos + 3 * index.tip_center_site[f];
      const double error = mju_dist3(pos, target.center.data());
      if (error < best_error) best_error = error, best = q;
    }
    for (size_t c = 0; c < joints.size(); ++c) result.q[joints[c]] = best[c];
    result.pad_error[f] = best_error;
    result.worst_error = std::max(result.worst_error, result.pad_error[f]);
    if (result.pad_error[f] > params.tolerance) result.converged = false;
  }
  return result;
}

}  // namespace t2m::optimization
