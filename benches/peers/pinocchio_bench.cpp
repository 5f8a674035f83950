// Pinocchio's side of benches/peers/run.sh: reads the arms kinestat wrote (DH rows and link
// inertias in the DH link frames), builds the same models joint by joint, times forward
// kinematics, the Jacobian (WORLD, and LOCAL by computeJointJacobian), rnea, crba and aba (in
// both conventions), and prints the results at the
// benchmark configuration (for the comparison with kinestat) and the median time per call.
//
// Built by run.sh against the PyPI wheel `pin` (headers and libpinocchio_default) and
// Debian's Eigen 3.4, -O3 -march=native unless told otherwise.
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/frames.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace pinocchio;

struct Arm {
  std::string name;
  bool modified = false;
  std::vector<std::array<double, 4>> rows;   // d, a, theta, alpha
  std::vector<std::array<double, 10>> bodies; // m, c(3), Ixx Ixy Ixz Iyy Iyz Izz
  Eigen::VectorXd q, v, a, tau;
};

static SE3 rot_x(double t) { return SE3(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).toRotationMatrix(), Eigen::Vector3d::Zero()); }
static SE3 rot_z(double t) { return SE3(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero()); }
static SE3 trans(double x, double y, double z) { return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, y, z)); }

static Model build(const Arm &arm) {
  Model model;
  JointIndex parent = 0;
  SE3 placement = SE3::Identity();
  for (size_t k = 0; k < arm.rows.size(); ++k) {
    auto [d, a, theta, alpha] = arm.rows[k];
    const auto &b = arm.bodies[k];
    Eigen::Matrix3d inertia;
    inertia << b[4], b[5], b[6], b[5], b[7], b[8], b[6], b[8], b[9];
    Inertia body(b[0], Eigen::Vector3d(b[1], b[2], b[3]), inertia);
    if (arm.modified) {
      // Joint k turns about z of DH frame k: frame k = frame k-1 · Rx(α) Tx(a) Rz(θ) Tz(d) · Rz(q).
      SE3 joint_placement = rot_x(alpha) * trans(a, 0, 0) * rot_z(theta) * trans(0, 0, d);
      JointIndex j = model.addJoint(parent, JointModelRZ(), placement * joint_placement, "j" + std::to_string(k));
      model.appendBodyToJoint(j, body, SE3::Identity());
      parent = j;
      placement = SE3::Identity();
    } else {
      // Joint k turns about z of DH frame k-1; frame k = joint frame · Rz(θ) Tz(d) Tx(a) Rx(α).
      JointIndex j = model.addJoint(parent, JointModelRZ(), placement, "j" + std::to_string(k));
      SE3 link = rot_z(theta) * trans(0, 0, d) * trans(a, 0, 0) * rot_x(alpha);
      model.appendBodyToJoint(j, body, link);
      parent = j;
      placement = link;
    }
  }
  // The last DH frame, for the pose.
  model.addFrame(Frame("end", parent, 0, placement, OP_FRAME));
  model.gravity.linear(Eigen::Vector3d(0, 0, -9.80665));
  return model;
}

template <int N> static Eigen::Matrix<double, N, 6> pinv(const Eigen::Matrix<double, 6, N> &j) {
  Eigen::Matrix<double, 6, 6> g = j * j.transpose();
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(g);
  Eigen::Matrix<double, N, 6> x = llt.solve(j).transpose();
  Eigen::Matrix<double, 6, 6> e = Eigen::Matrix<double, 6, 6>::Identity() - j * x;
  return x + x * e;
}

template <class F> static double median_ns(F &&f, int batch = 20000, int batches = 15) {
  std::vector<double> t;
  for (int i = 0; i < 3 * batch; ++i) f();
  for (int r = 0; r < batches; ++r) {
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < batch; ++i) f();
    auto end = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::nano>(end - start).count() / batch);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

static void print_vector(const char *key, const Eigen::MatrixXd &m) {
  std::printf("\"%s\": [", key);
  // Row-major.
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j)
      std::printf("%s%.17g", (i == 0 && j == 0) ? "" : ", ", m(i, j));
  std::printf("]");
}

int main(int argc, char **argv) {
  if (argc < 2) { std::fprintf(stderr, "usage: pinocchio_bench arms.txt\n"); return 2; }
  std::ifstream in(argv[1]);
  std::vector<Arm> arms;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    auto read = [&](Eigen::VectorXd &x) { std::vector<double> v; double d; while (s >> d) v.push_back(d); x = Eigen::Map<Eigen::VectorXd>(v.data(), v.size()); };
    if (tag == "arm") { Arm a; std::string conv; s >> a.name >> conv; a.modified = conv == "modified"; arms.push_back(a); }
    else if (tag == "row") { std::array<double, 4> r; for (auto &x : r) s >> x; arms.back().rows.push_back(r); }
    else if (tag == "body") { std::array<double, 10> b; for (auto &x : b) s >> x; arms.back().bodies.push_back(b); }
    else if (tag == "q") read(arms.back().q);
    else if (tag == "v") read(arms.back().v);
    else if (tag == "a") read(arms.back().a);
    else if (tag == "tau") read(arms.back().tau);
  }
  std::printf("{\"pinocchio\": \"%d.%d.%d\", \"arms\": {", PINOCCHIO_MAJOR_VERSION, PINOCCHIO_MINOR_VERSION, PINOCCHIO_PATCH_VERSION);
  for (size_t i = 0; i < arms.size(); ++i) {
    const Arm &arm = arms[i];
    Model model = build(arm);
    Data data(model);
    const int n = model.nv;
    const JointIndex last = model.njoints - 1;
    const FrameIndex end = model.getFrameId("end");
    Data::Matrix6x jac(6, n);
    // Results at the configuration.
    forwardKinematics(model, data, arm.q);
    updateFramePlacement(model, data, end);
    SE3 pose = data.oMf[end];
    jac.setZero();
    computeJointJacobians(model, data, arm.q);
    getJointJacobian(model, data, last, WORLD, jac);
    Eigen::VectorXd tau = rnea(model, data, arm.q, arm.v, arm.a);
    crba(model, data, arm.q, Convention::WORLD);
    Eigen::MatrixXd m = data.M;
    m.triangularView<Eigen::StrictlyLower>() = m.transpose();
    Eigen::VectorXd ddq = aba(model, data, arm.q, arm.v, arm.tau, Convention::WORLD);
    Eigen::MatrixXd h(3, 4);
    h << pose.rotation(), pose.translation();
    std::printf("%s\"%s\": {", i ? ", " : "", arm.name.c_str());
    print_vector("pose", h); std::printf(", ");
    print_vector("jacobian", jac); std::printf(", ");
    print_vector("rnea", tau.transpose()); std::printf(", ");
    print_vector("crba", m); std::printf(", ");
    print_vector("aba", ddq.transpose()); std::printf(", ");
    // Times: each the call a user makes for the result above.
    volatile double sink = 0;
    double fk = median_ns([&] { forwardKinematics(model, data, arm.q); sink = data.oMi[last].translation()[0]; });
    double jt = median_ns([&] { computeJointJacobians(model, data, arm.q); getJointJacobian(model, data, last, WORLD, jac); sink = jac(0, 0); });
    double rn = median_ns([&] { sink = rnea(model, data, arm.q, arm.v, arm.a)[0]; });
    double cr = median_ns([&] { sink = crba(model, data, arm.q, Convention::WORLD)(0, 0); });
    double ab = median_ns([&] { sink = aba(model, data, arm.q, arm.v, arm.tau, Convention::WORLD)[0]; });
    // The other convention of each (Pinocchio's faster one is the comparison), each checked
    // against the WORLD result: the last joint's Jacobian in its own frame by
    // computeJointJacobian (its action by oMi is the WORLD one), crba and aba in LOCAL.
    Data::Matrix6x local(6, n);
    local.setZero();
    computeJointJacobian(model, data, arm.q, last, local);
    Data::Matrix6x moved = data.oMi[last].toActionMatrix() * local;
    Eigen::MatrixXd m_local = crba(model, data, arm.q, Convention::LOCAL);
    m_local.triangularView<Eigen::StrictlyLower>() = m_local.transpose();
    Eigen::VectorXd ddq_local = aba(model, data, arm.q, arm.v, arm.tau, Convention::LOCAL);
    if ((moved - jac).cwiseAbs().maxCoeff() > 1e-12 || (m_local - m).cwiseAbs().maxCoeff() > 1e-10 * (1 + m.cwiseAbs().maxCoeff())
        || (ddq_local - ddq).cwiseAbs().maxCoeff() > 1e-8 * (1 + ddq.cwiseAbs().maxCoeff())) {
      std::fprintf(stderr, "%s: Pinocchio's LOCAL results differ from its WORLD ones\n", arm.name.c_str());
      return 1;
    }
    double jt_local = median_ns([&] { computeJointJacobian(model, data, arm.q, last, local); sink = local(0, 0); });
    double cr_local = median_ns([&] { sink = crba(model, data, arm.q, Convention::LOCAL)(0, 0); });
    double ab_local = median_ns([&] { sink = aba(model, data, arm.q, arm.v, arm.tau, Convention::LOCAL)[0]; });
    // J# of the WORLD Jacobian with identity metrics, eq. 4.7 by Eigen's LLT with one
    // Newton step (what kinestat's fast path computes), X = Jᵀ (J Jᵀ)⁻¹, X += X (I − J X),
    // on fixed-size matrices as a careful user writes it (6 × 6 and 6 × 7 here).
    Eigen::MatrixXd jsharp;
    double js = 0;
    if (n == 6) {
      Eigen::Matrix<double, 6, 6> j6 = jac;
      jsharp = pinv(j6);
      js = median_ns([&] { sink = pinv(j6)(0, 0); });
    } else if (n == 7) {
      Eigen::Matrix<double, 6, 7> j7 = jac;
      jsharp = pinv(j7);
      js = median_ns([&] { sink = pinv(j7)(0, 0); });
    }
    (void)sink;
    print_vector("jsharp", jsharp); std::printf(", ");
    std::printf("\"ns\": {\"forward_kinematics\": %.1f, \"jacobian\": %.1f, \"rnea\": %.1f, \"crba\": %.1f, \"aba\": %.1f, \"jsharp\": %.1f, "
                "\"jacobian_local\": %.1f, \"crba_local\": %.1f, \"aba_local\": %.1f}}", fk, jt, rn, cr, ab, js, jt_local, cr_local, ab_local);
  }
  std::printf("}}\n");
  return 0;
}
