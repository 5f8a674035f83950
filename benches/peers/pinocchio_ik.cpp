// Pinocchio's side of benches/peers/ik.sh: closed-loop inverse kinematics (CLIK) as Pinocchio's
// documentation writes it (examples/inverse-kinematics.cpp: the error log6(ᵒM_frame⁻¹ ᵒM_des)
// in the frame, the Jacobian through Jlog6, a damped least-squares step Jᵀ (J Jᵀ + λ I)⁻¹ e,
// pinocchio::integrate with DT = 0.1, stop when ‖e‖ < eps), with the joint limits clamped
// after each step and, for TRAC-IK's protocol, restarts from random positions within the
// limits until the 5 ms budget is spent. eps = 1e-5 on the documented mixed norm (so that
// both parts are within the protocol's 1e-5; the answers are checked again, apart, by the
// Rust side).
//
// Reads the arms kinestat wrote (benches/peers/ik.rs --export: each joint's frame at zero and
// axis, its limits, the tool, the seed and the targets), builds each as a Pinocchio model of
// revolute joints with an operational frame at the tool, and prints per arm "arm NAME" and per
// target "ok|fail time_ns iterations q…".
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/spatial.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace pinocchio;

struct Arm {
  std::string name;
  std::vector<SE3> frames; // joint frames at zero, in the base
  std::vector<Eigen::Vector3d> axes;
  std::vector<double> lower, upper;
  SE3 tool;
  Eigen::VectorXd seed;
  std::vector<SE3> targets;
};

static SE3 read_se3(std::istringstream &s) {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s >> r(i, j);
  s >> t(0) >> t(1) >> t(2);
  return SE3(r, t);
}

int main(int argc, char **argv) {
  if (argc < 2) { std::fprintf(stderr, "usage: pinocchio_ik arms.txt\n"); return 2; }
  std::ifstream in(argv[1]);
  std::vector<Arm> arms;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "arm") { Arm a; s >> a.name; arms.push_back(a); }
    else if (tag == "joint") {
      Arm &a = arms.back();
      a.frames.push_back(read_se3(s));
      Eigen::Vector3d axis; s >> axis(0) >> axis(1) >> axis(2);
      double l, u; s >> l >> u;
      a.axes.push_back(axis); a.lower.push_back(l); a.upper.push_back(u);
    }
    else if (tag == "tool") arms.back().tool = read_se3(s);
    else if (tag == "seed") { std::vector<double> v; double d; while (s >> d) v.push_back(d); arms.back().seed = Eigen::Map<Eigen::VectorXd>(v.data(), v.size()); }
    else if (tag == "target") arms.back().targets.push_back(read_se3(s));
  }
  const double eps = 1e-5, DT = 1e-1, damp = 1e-6;
  const int IT_MAX = 1000;
  const auto budget = std::chrono::microseconds(5000);
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Arm &arm : arms) {
    Model model;
    JointIndex parent = 0;
    SE3 previous = SE3::Identity();
    for (size_t k = 0; k < arm.frames.size(); ++k) {
      JointIndex j = model.addJoint(parent, JointModelRevoluteUnaligned(arm.axes[k]), previous.actInv(arm.frames[k]), "j" + std::to_string(k));
      model.appendBodyToJoint(j, Inertia::Identity(), SE3::Identity());
      parent = j;
      previous = arm.frames[k];
    }
    const FrameIndex tool = model.addFrame(Frame("tool", parent, 0, arm.tool, OP_FRAME));
    const int n = model.nv;
    Eigen::VectorXd lower = Eigen::Map<const Eigen::VectorXd>(arm.lower.data(), n);
    Eigen::VectorXd upper = Eigen::Map<const Eigen::VectorXd>(arm.upper.data(), n);
    model.lowerPositionLimit = lower;
    model.upperPositionLimit = upper;
    Data data(model);
    Data::Matrix6x J(6, n);
    Data::Matrix6 Jlog, JJt;
    Eigen::Matrix<double, 6, 1> err;
    Eigen::VectorXd v(n), q(n);
    std::printf("arm %s\n", arm.name.c_str());
    for (const SE3 &oMdes : arm.targets) {
      auto start = std::chrono::steady_clock::now();
      q = arm.seed;
      bool success = false;
      long iterations = 0;
      while (!success && std::chrono::steady_clock::now() - start < budget) {
        for (int i = 0;; i++) {
          forwardKinematics(model, data, q);
          updateFramePlacement(model, data, tool);
          const SE3 iMd = data.oMf[tool].actInv(oMdes);
          err = log6(iMd).toVector();
          if (err.norm() < eps) { success = true; break; }
          if (i >= IT_MAX || std::chrono::steady_clock::now() - start >= budget) break;
          ++iterations;
          J.setZero();
          computeFrameJacobian(model, data, q, tool, LOCAL, J);
          Jlog6(iMd.inverse(), Jlog);
          J = -Jlog * J;
          JJt.noalias() = J * J.transpose();
          JJt.diagonal().array() += damp;
          v.noalias() = -J.transpose() * JJt.ldlt().solve(err);
          q = integrate(model, q, v * DT);
          q = q.cwiseMax(lower).cwiseMin(upper);
        }
        if (!success)
          for (int k = 0; k < n; ++k) {
            double l = std::max(lower(k), -M_PI), u = std::min(upper(k), M_PI);
            q(k) = l + (u - l) * unit(random);
          }
      }
      double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
      std::printf("%s %.0f %ld", success ? "ok" : "fail", ns, iterations);
      for (int k = 0; k < n; ++k) std::printf(" %.17g", q(k));
      std::printf("\n");
    }
  }
  return 0;
}
