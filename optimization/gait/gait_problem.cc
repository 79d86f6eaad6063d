#include "optimization/gait/gait_problem.h"
#include "optimization/gait/gait_trajectory.h"

#include <algorithm>
#include <cmath>

#include "common/fingertip.h"
#include "optimization/gait/contact_constraints.h"
#include "optimization/gait/rate_constraints.h"
#include "sim/kinematics/grasp_pose.h"

namespace t2m::optimization {

GaitProblem::GaitProblem(const sim::Scene& scene, const GaitSchedule& gait,
                         const GaitNlpParams& params,
                         const GaitHorizon& horizon)
    : scene_(scene),
      params_(params),
      horizon_(horizon),
      gait_(gait),
      schedule_(
          horizon.receding
              ? RecedingKnots(ResolveKnots(gait, params.knots), horizon.phase)
              : ResolveKnots(gait, params.knots)),
      kinematics_(scene, params.knots) {
  ValidateGaitParams(params);
  context_.profile = &scene.profile();
  context_.schedule = &schedule_;
  context_.params = &params_;
  context_.layout.knots = params.knots;
  context_.contact_angles = sim::ContactAngles(scene);
  for (int f = 0; f < sim::kNumFingers; ++f)
    context_.contact_angles[f] += f == static_cast<int>(sim::Finger::kThumb)
                                      ? params.thumb_angle_offset
                                      : params.finger_angle_offset;
  const sim::SceneParams& sp = scene.params();
  context_.contact_z =
      sp.bottle_height + params.height_fraction * sp.lid.height;
  const int knots = params.knots;
  for (int k = 0; k < knots; ++k)
    for (int f = 0; f < sim::kNumFingers; ++f) {
      if (schedule_.contact[k][f])
        AddBlock(std::make_unique<HoldConstraint>(context_, k, f));
      else
        AddBlock(std::make_unique<SwingConstraint>(context_, k, f));
    }
  for (int k = 0; k < num_rate_pairs(); ++k) {
    AddBlock(std::make_unique<JointRateConstraint>(context_, k));
    AddBlock(std::make_unique<LidRateConstraint>(context_, k));
  }
  if (horizon_.receding)
    AddBlock(std::make_unique<HorizonRotationConstraint>(context_));
  BuildHessianStructure();
}

void GaitProblem::AddBlock(std::unique_ptr<GaitConstraint> constraint) {
  Block block;
  block.first_row = num_rows_;
  block.first_nonzero = static_cast<int>(jac_rows_.size());
  std::vector<int> rows, columns;
  constraint->Sparsity(rows, columns);
  for (size_t e = 0; e < rows.size(); ++e) {
    jac_rows_.push_back(block.first_row + rows[e]);
    jac_cols_.push_back(columns[e]);
  }
  num_rows_ += constraint->num_rows();
  block.constraint = std::move(constraint);
  blocks_.push_back(std::move(block));
}

void GaitProblem::SetStart(double lid_angle, const sim::JointValues* hand,
                           double hand_weight, const HeldContacts* held) {
  context_.pinned = held ? held->held : std::array<bool, sim::kNumFingers>{};
  if (held) context_.pinned_psi = held->psi;
  start_angle_ = lid_angle;
  hand_weight_ = hand ? hand_weight : 0;
  has_start_hand_ = hand != nullptr;
  if (hand) start_hand_ = *hand;
}

void GaitProblem::SetTerminal(const sim::JointValues* pose, double weight) {
  terminal_weight_ = pose ? weight : 0;
  if (pose) terminal_pose_ = *pose;
}

void GaitProblem::Bounds(double* xl, double* xu, double* gl, double* gu) const {
  const int knots = context_.layout.knots;
  for (int k = 0; k < knots; ++k) {
    for (int j = 0; j < kJoints; ++j) {
      xl[QIndex(k, j)] = sim::kHandJoints[j].lower;
      xu[QIndex(k, j)] = sim::kHandJoints[j].upper;
    }
    if (k == 0 && horizon_.receding && has_start_hand_)
      for (int j = 0; j < kJoints; ++j) {
        // Reachable from the command in effect within one knot, inside the
        // range (a command outside it is clamped first).
        const double lo = sim::kHandJoints[j].lower,
                     hi = sim::kHandJoints[j].upper;
        const double from = std::clamp(start_hand_[j], lo, hi);
        const double step = JointStepBound(params_, j);
        xl[QIndex(0, j)] = std::max(lo, from - step);
        xu[QIndex(0, j)] = std::min(hi, from + step);
      }
    // A cycle starts exactly at the lid's angle. A receding horizon lets
    // θ_0 give a little (pulled back by kStartLidWeight): the holds kept
    // from the measured pads fix the lid too, and measured joints and lid
    // angle never agree exactly (a fixed θ_0 made re-solves infeasible by
    // 0.1-0.4 mm at joint limits).
    const double give = horizon_.receding ? kStartLidGive : 0.0;
    xl[ThetaIndex(k)] = start_angle_ + (k == 0 ? -give : -params_.max_rotation);
    xu[ThetaIndex(k)] =
        start_angle_ + (k == 0 ? give : 2 * params_.max_rotation);
  }
  xl[DeltaIndex()] = 0;  // turn in the opening direction only
  xu[DeltaIndex()] = params_.max_rotation;
  for (const Block& b : blocks_)
    b.constraint->Bounds(gl + b.first_row, gu + b.first_row);
}

double GaitProblem::Objective(const double* x) const {
  double f = -params_.rotation_weight * x[DeltaIndex()];
  const int last = context_.layout.knots - 1;
  for (int j = 0; j < kJoints; ++j) {
    const double d = x[QIndex(0, j)] - start_hand_[j];
    const double e = x[QIndex(last, j)] - terminal_pose_[j];
    f += hand_weight_ * d * d + terminal_weight_ * e * e;
  }
  const double lid_offset = x[ThetaIndex(0)] - start_angle_;
  f += StartLidWeight() * lid_offset * lid_offset;
  for (int k = 0; k < context_.layout.knots; ++k) {
    const int next = (k + 1) % context_.layout.knots,
              prev = (k + context_.layout.knots - 1) % context_.layout.knots;
    for (int j = 0; j < kJoints; ++j) {
      const double a =
          x[QIndex(next, j)] - 2 * x[QIndex(k, j)] + x[QIndex(prev, j)];
      const double b = x[QIndex(next, j)] - x[QIndex(k, j)];
      if (HasSecondDifference(k)) f += params_.smoothness_weight * a * a;
      if (HasFirstDifference(k)) f += params_.effort_weight * b * b;
    }
  }
  return f;
}

void GaitProblem::ObjectiveGradient(const double* x, double* grad) const {
  std::fill(grad, grad + num_variables(), 0.0);
  grad[DeltaIndex()] = -params_.rotation_weight;
  const int last = context_.layout.knots - 1;
  for (int j = 0; j < kJoints; ++j) {
    grad[QIndex(0, j)] += 2 * hand_weight_ * (x[QIndex(0, j)] - start_hand_[j]);
    grad[QIndex(last, j)] +=
        2 * terminal_weight_ * (x[QIndex(last, j)] - terminal_pose_[j]);
  }
  grad[ThetaIndex(0)] +=
      2 * StartLidWeight() * (x[ThetaIndex(0)] - start_angle_);
  for (int k = 0; k < context_.layout.knots; ++k) {
    const int next = (k + 1) % context_.layout.knots,
              prev = (k + context_.layout.knots - 1) % context_.layout.knots;
    for (int j = 0; j < kJoints; ++j) {
      const double a =
          x[QIndex(next, j)] - 2 * x[QIndex(k, j)] + x[QIndex(prev, j)];
      const double b = x[QIndex(next, j)] - x[QIndex(k, j)];
      const double ws = HasSecondDifference(k) ? params_.smoothness_weight : 0;
      const double we = HasFirstDifference(k) ? params_.effort_weight : 0;
      grad[QIndex(next, j)] += 2 * ws * a + 2 * we * b;
      grad[QIndex(k, j)] += -4 * ws * a - 2 * we * b;
      grad[QIndex(prev, j)] += 2 * ws * a;
    }
  }
}

void GaitProblem::Constraints(const double* x, double* g) {
  kinematics_.Update(context_.layout, x);
  for (const Block& b : blocks_)
    b.constraint->Values(x, kinematics_, g + b.first_row);
}

void GaitProblem::JacobianValues(const double* x, double* values) {
  kinematics_.Update(context_.layout, x);
  for (const Block& b : blocks_)
    b.constraint->JacobianValues(x, kinematics_, values + b.first_nonzero);
}

std::vector<double> GaitProblem::InitialGuess() const {
  std::vector<double> x(num_variables(), 0.0);
  for (int k = 0; k < context_.layout.knots; ++k)
    x[ThetaIndex(k)] =
        start_angle_ + params_.initial_rotation * k / context_.layout.knots;
  x[DeltaIndex()] = params_.initial_rotation;
  const sim::SceneParams& sp = scene_.params();
  const sim::LidProfile hover_profile(sp.lid.shape,
                                      sp.lid.radius + common::kFingertipRadius +
                                          params_.swing_clearance + 0.003);
  const double offset = common::kFingertipRadius + params_.squeeze;
  sim::DataPtr scratch = sim::MakeData(scene_.model());
  GraspIkParams ik;
  ik.max_iterations = 50;
  sim::JointValues q = RestPose(scene_);
  for (int k = 0; k < context_.layout.knots; ++k) {
    const double theta = x[ThetaIndex(k)];
    GraspTargets targets;
    for (int f = 0; f < sim::kNumFingers; ++f) {
      Vec2 xy;
      if (schedule_.contact[k][f]) {
        const double psi = context_.HoldPsi(x.data(), k, f);
        xy = Rotate(theta, RimContactAt(scene_.profile(), psi, offset).point);
      } else {
        const sim::RimPoint p =
            hover_profile.PointAtAngle(context_.contact_angles[f] - theta);
        xy = Rotate(theta, p.position);
      }
      targets[f] = sim::FlatPadTarget({xy[0], xy[1], context_.contact_z});
    }
    ik.approach = k == 0;
    q = SolveGraspIk(scene_, scratch.get(), targets, q, ik).q;
    for (int j = 0; j < kJoints; ++j) x[QIndex(k, j)] = q[j];
  }
  return x;
}

GaitTrajectory GaitProblem::ToTrajectory(const double* x) const {
  GaitTrajectory t;
  const sim::SceneParams& sp = scene_.params();
  t.lid_shape = sim::LidShapeName(sp.lid.shape);
  t.lid_radius = sp.lid.radius;
  t.params = params_;
  t.gait = gait_;
  t.schedule = schedule_;
  t.contact_angles = context_.contact_angles;
  for (int k = 0; k < context_.layout.knots; ++k) {
    sim::JointValues q;
    for (int j = 0; j < kJoints; ++j) q[j] = x[QIndex(k, j)];
    t.q.push_back(q);
    t.lid_angle.push_back(x[ThetaIndex(k)] - start_angle_);
  }
  t.rotation = x[DeltaIndex()];
  t.start_lid_angle = start_angle_;
  return t;
}

}  // namespace t2m::optimization
