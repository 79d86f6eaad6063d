#include "optimization/gait_problem.h"

#include <algorithm>
#include <cmath>

#include "sim/kinematics/grasp_pose.h"
#include "common/fingertip.h"

namespace t2m::optimization {

GaitProblem::GaitProblem(const sim::Scene& scene, const GaitSchedule& gait,
                         const GaitNlpParams& params)
    : scene_(scene),
      params_(params),
      gait_(gait),
      schedule_(ResolveKnots(gait, params.knots)),
      knots_(params.knots),
      n_((kJoints + 1) * params.knots + 1),
      contact_angles_(sim::ContactAngles(scene)),
      data_(sim::MakeData(scene.model())) {
  ValidateGaitParams(params);
  for (int f = 0; f < sim::kNumFingers; ++f)
    contact_angles_[f] += f == static_cast<int>(sim::Finger::kThumb)
                              ? params.thumb_angle_offset
                              : params.finger_angle_offset;
  for (int j = 0; j < kJoints; ++j)
    finger_joints_[static_cast<int>(sim::kHandJoints[j].finger)].push_back(j);
  const sim::SceneParams& sp = scene.params();
  contact_z_ = sp.bottle_height + params.height_fraction * sp.lid.height;

  auto add = [this](int row, int col) {
    jac_rows_.push_back(row);
    jac_cols_.push_back(col);
  };
  for (int k = 0; k < knots_; ++k)
    for (int f = 0; f < sim::kNumFingers; ++f) {
      const bool hold = schedule_.contact[k][f];
      for (int a = 0; a < (hold ? 3 : 1); ++a) {
        const int row = static_cast<int>(rows_.size());
        rows_.push_back({hold ? RowType::kHold : RowType::kSwing, k, f, a});
        for (int j : finger_joints_[f]) add(row, QIndex(k, j));
        add(row, ThetaIndex(k));
        if (!hold) continue;
        const int start = schedule_.hold_start[k][f];
        if (start != k) add(row, ThetaIndex(start));
        if (schedule_.hold_wraps[k][f]) add(row, DeltaIndex());
      }
    }
  for (int k = 0; k < knots_; ++k) {
    const int next = (k + 1) % knots_;
    for (int j = 0; j < kJoints; ++j) {
      const int row = static_cast<int>(rows_.size());
      rows_.push_back({RowType::kJointRate, k, j, 0});
      add(row, QIndex(next, j));
      add(row, QIndex(k, j));
    }
    const int row = static_cast<int>(rows_.size());
    rows_.push_back({RowType::kLidRate, k, 0, 0});
    add(row, ThetaIndex(next));
    add(row, ThetaIndex(k));
    if (next == 0) add(row, DeltaIndex());
  }
  tip_pos_.resize(knots_ * sim::kNumFingers * 3);
  tip_jac_.resize(knots_ * sim::kNumFingers * 3 * 5);
}

void GaitProblem::Bounds(double* xl, double* xu, double* gl, double* gu) const {
  for (int k = 0; k < knots_; ++k) {
    for (int j = 0; j < kJoints; ++j) {
      xl[QIndex(k, j)] = sim::kHandJoints[j].lower;
      xu[QIndex(k, j)] = sim::kHandJoints[j].upper;
    }
    xl[ThetaIndex(k)] = k == 0 ? 0.0 : -params_.max_rotation;
    xu[ThetaIndex(k)] = k == 0 ? 0.0 : 2 * params_.max_rotation;
  }
  xl[DeltaIndex()] = 0;  // turn in the opening direction only
  xu[DeltaIndex()] = params_.max_rotation;
  const double dt = params_.period / knots_;
  for (size_t r = 0; r < rows_.size(); ++r) {
    switch (rows_[r].type) {
      case RowType::kHold:
        gl[r] = gu[r] = 0;
        break;
      case RowType::kSwing:
        gl[r] = common::kFingertipRadius +
                RequiredClearance(schedule_, params_, rows_[r].knot,
                                  rows_[r].finger_or_joint);
        gu[r] = 1e19;  // Ipopt's "no bound"
        break;
      case RowType::kJointRate:
        gu[r] = params_.max_joint_velocity * dt;
        gl[r] = -gu[r];
        break;
      case RowType::kLidRate:
        gu[r] = params_.max_lid_velocity * dt;
        gl[r] = -gu[r];
        break;
    }
  }
}

double GaitProblem::HoldStartAngle(const double* x, int k, int f) const {
  const int start = schedule_.hold_start[k][f];
  return x[ThetaIndex(start)] -
         (schedule_.hold_wraps[k][f] ? x[DeltaIndex()] : 0);
}

void GaitProblem::UpdateKinematics(const double* x) {
  if (!cached_x_.empty() && std::equal(x, x + n_, cached_x_.begin())) return;
  cached_x_.assign(x, x + n_);
  const mjModel* m = scene_.model();
  const sim::SceneIndex& index = scene_.index();
  std::vector<mjtNum> jacp(3 * m->nv);
  for (int k = 0; k < knots_; ++k) {
    for (int j = 0; j < kJoints; ++j)
      data_->qpos[index.joint_qpos[j]] = x[QIndex(k, j)];
    mj_kinematics(m, data_.get());
    mj_comPos(m, data_.get());
    for (int f = 0; f < sim::kNumFingers; ++f) {
      const int site = index.tip_center_site[f];
      double* pos = &tip_pos_[(k * sim::kNumFingers + f) * 3];
      mju_copy3(pos, data_->site_xpos + 3 * site);
      mj_jacSite(m, data_.get(), jacp.data(), nullptr, site);
      double* jac = &tip_jac_[(k * sim::kNumFingers + f) * 15];
      for (int a = 0; a < 3; ++a)
        for (size_t c = 0; c < finger_joints_[f].size(); ++c)
          jac[a * 5 + c] =
              jacp[a * m->nv + index.joint_dof[finger_joints_[f][c]]];
    }
  }
}

double GaitProblem::Objective(const double* x) const {
  double f = -params_.rotation_weight * x[DeltaIndex()];
  for (int k = 0; k < knots_; ++k) {
    const int next = (k + 1) % knots_, prev = (k + knots_ - 1) % knots_;
    for (int j = 0; j < kJoints; ++j) {
      const double a =
          x[QIndex(next, j)] - 2 * x[QIndex(k, j)] + x[QIndex(prev, j)];
      const double b = x[QIndex(next, j)] - x[QIndex(k, j)];
      f += params_.smoothness_weight * a * a + params_.effort_weight * b * b;
    }
  }
  return f;
}

void GaitProblem::ObjectiveGradient(const double* x, double* grad) const {
  std::fill(grad, grad + n_, 0.0);
  grad[DeltaIndex()] = -params_.rotation_weight;
  const double ws = params_.smoothness_weight, we = params_.effort_weight;
  for (int k = 0; k < knots_; ++k) {
    const int next = (k + 1) % knots_, prev = (k + knots_ - 1) % knots_;
    for (int j = 0; j < kJoints; ++j) {
      const double a =
          x[QIndex(next, j)] - 2 * x[QIndex(k, j)] + x[QIndex(prev, j)];
      const double b = x[QIndex(next, j)] - x[QIndex(k, j)];
      grad[QIndex(next, j)] += 2 * ws * a + 2 * we * b;
      grad[QIndex(k, j)] += -4 * ws * a - 2 * we * b;
      grad[QIndex(prev, j)] += 2 * ws * a;
    }
  }
}

void GaitProblem::Constraints(const double* x, double* g) {
  UpdateKinematics(x);
  const double offset = common::kFingertipRadius + params_.squeeze;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const int k = row.knot;
    switch (row.type) {
      case RowType::kHold: {
        const int f = row.finger_or_joint;
        const double* p = &tip_pos_[(k * sim::kNumFingers + f) * 3];
        if (row.axis == 2) {
          g[r] = p[2] - contact_z_;
          break;
        }
        const double psi = contact_angles_[f] - HoldStartAngle(x, k, f);
        const Vec2 target =
            Rotate(x[ThetaIndex(k)],
                   RimContactAt(scene_.profile(), psi, offset).point);
        g[r] = p[row.axis] - target[row.axis];
        break;
      }
      case RowType::kSwing: {
        const double* p =
            &tip_pos_[(k * sim::kNumFingers + row.finger_or_joint) * 3];
        g[r] = SupportDistance(scene_.profile(),
                               Rotate(-x[ThetaIndex(k)], {p[0], p[1]}));
        break;
      }
      case RowType::kJointRate: {
        const int j = row.finger_or_joint;
        g[r] = x[QIndex((k + 1) % knots_, j)] - x[QIndex(k, j)];
        break;
      }
      case RowType::kLidRate: {
        const int next = (k + 1) % knots_;
        g[r] = x[ThetaIndex(next)] + (next == 0 ? x[DeltaIndex()] : 0) -
               x[ThetaIndex(k)];
        break;
      }
    }
  }
}

void GaitProblem::JacobianValues(const double* x, double* values) {
  UpdateKinematics(x);
  const double offset = common::kFingertipRadius + params_.squeeze;
  size_t e = 0;  // walks the sparsity in construction order
  for (const Row& row : rows_) {
    const int k = row.knot;
    switch (row.type) {
      case RowType::kHold: {
        const int f = row.finger_or_joint, a = row.axis;
        const double* jac = &tip_jac_[(k * sim::kNumFingers + f) * 15];
        for (size_t c = 0; c < finger_joints_[f].size(); ++c)
          values[e++] = jac[a * 5 + c];
        const int start = schedule_.hold_start[k][f];
        const double theta = x[ThetaIndex(k)];
        const RimContact rim =
            RimContactAt(scene_.profile(),
                         contact_angles_[f] - HoldStartAngle(x, k, f), offset);
        // c = p − R(θ_k)·P(φ − α_s): ∂c/∂θ_k = −R'P, ∂c/∂α_s = +R·P'.
        const Vec2 d_theta = RotateDerivative(theta, rim.point);
        const Vec2 d_start = Rotate(theta, rim.dpoint);
        const double dk = a == 2 ? 0 : -d_theta[a];
        const double ds = a == 2 ? 0 : d_start[a];
        if (start == k) {
          values[e++] = dk + ds;
        } else {
          values[e++] = dk;
          values[e++] = ds;
        }
        if (schedule_.hold_wraps[k][f]) values[e++] = -ds;  // α_s = θ_s − Δ
        break;
      }
      case RowType::kSwing: {
        const int f = row.finger_or_joint;
        const double* p = &tip_pos_[(k * sim::kNumFingers + f) * 3];
        const double* jac = &tip_jac_[(k * sim::kNumFingers + f) * 15];
        const double theta = x[ThetaIndex(k)];
        Vec2 grad;
        SupportDistance(scene_.profile(), Rotate(-theta, {p[0], p[1]}), &grad);
        // g = D(R(−θ)·p): ∂g/∂q = ∇D·R(−θ)·J, ∂g/∂θ = −∇D·R'(−θ)·p.
        for (size_t c = 0; c < finger_joints_[f].size(); ++c) {
          const Vec2 column = Rotate(-theta, {jac[c], jac[5 + c]});
          values[e++] = grad[0] * column[0] + grad[1] * column[1];
        }
        const Vec2 d = RotateDerivative(-theta, {p[0], p[1]});
        values[e++] = -(grad[0] * d[0] + grad[1] * d[1]);
        break;
      }
      case RowType::kJointRate:
        values[e++] = 1;
        values[e++] = -1;
        break;
      case RowType::kLidRate:
        values[e++] = 1;
        values[e++] = -1;
        if ((k + 1) % knots_ == 0) values[e++] = 1;
        break;
    }
  }
}

std::vector<double> GaitProblem::InitialGuess() const {
  std::vector<double> x(n_, 0.0);
  for (int k = 0; k < knots_; ++k)
    x[ThetaIndex(k)] = params_.initial_rotation * k / knots_;
  x[DeltaIndex()] = params_.initial_rotation;
  const sim::SceneParams& sp = scene_.params();
  const sim::LidProfile hover_profile(
      sp.lid.shape,
      sp.lid.radius + common::kFingertipRadius + params_.swing_clearance + 0.003);
  const double offset = common::kFingertipRadius + params_.squeeze;
  sim::DataPtr scratch = sim::MakeData(scene_.model());
  GraspIkParams ik;
  ik.max_iterations = 50;
  sim::JointValues q = RestPose(scene_);
  for (int k = 0; k < knots_; ++k) {
    const double theta = x[ThetaIndex(k)];
    GraspTargets targets;
    for (int f = 0; f < sim::kNumFingers; ++f) {
      Vec2 xy;
      if (schedule_.contact[k][f]) {
        const double psi = contact_angles_[f] - HoldStartAngle(x.data(), k, f);
        xy = Rotate(theta, RimContactAt(scene_.profile(), psi, offset).point);
      } else {
        const sim::RimPoint p =
            hover_profile.PointAtAngle(contact_angles_[f] - theta);
        xy = Rotate(theta, p.position);
      }
      targets[f].active = true;
      targets[f].center = {xy[0], xy[1], contact_z_};
      targets[f].end = {xy[0], xy[1], contact_z_ - common::kTipAxisDrop};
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
  t.contact_angles = contact_angles_;
  for (int k = 0; k < knots_; ++k) {
    sim::JointValues q;
    for (int j = 0; j < kJoints; ++j) q[j] = x[QIndex(k, j)];
    t.q.push_back(q);
    t.lid_angle.push_back(x[ThetaIndex(k)]);
  }
  t.rotation = x[DeltaIndex()];
  return t;
}

}  // namespace t2m::optimization
