// Free motion: free fall, a free asymmetric spinning grain, momentum in grain-grain collisions, blocked
// DOFs, removal.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ballast::solver {
namespace {

using test::box;
using test::material;

TEST(Dynamics, FreeFallFollowsTheLeapfrogSolutionAndTheParabola) {
  SimulationOptions o;
  o.dt = 1e-4;
  o.gravity = Vec3(0.3, -0.2, -9.81);
  o.damping = 0.0;  // Cundall damping would scale gravity's pull on a free grain too
  Simulation sim({box(Vec3(0.04, 0.03, 0.02))}, {material("m", 1e10, 1e5, 0.5, 2600)}, o);
  GrainSpec g;
  g.pose.t = Vec3(0.1, 0.2, 3.0);
  g.velocity = Vec3(1.0, 0.5, 2.0);
  sim.addGrain(g);
  const int n = 2000;
  for (int i = 0; i < n; ++i) sim.step();
  const double t = n * o.dt;
  const Vec3 v = sim.bodies().velocity[0], x = sim.bodies().pose[0].t;
  // Velocities live at half steps: v_{n-1/2} = v0 + g n dt; positions pick up the known g t dt / 2 offset.
  EXPECT_LT((v - (g.velocity + o.gravity * t)).norm(), 1e-12 * v.norm());
  const Vec3 leapfrog = g.pose.t + g.velocity * t + 0.5 * o.gravity * t * t + 0.5 * o.gravity * t * o.dt;
  EXPECT_LT((x - leapfrog).norm(), 1e-12 * x.norm());
  const Vec3 parabola = g.pose.t + g.velocity * t + 0.5 * o.gravity * t * t;
  EXPECT_LT((x - parabola).norm(), 0.5 * o.gravity.norm() * t * o.dt * 1.000001);
  EXPECT_NEAR(sim.time(), t, 1e-12);
  // Energy: kinetic gained = work of gravity (no contacts, no damping).
  EXPECT_LT(std::abs(sim.energy().balance()), 1e-9 * sim.energy().scale());
}

// Reference: Euler's equations and dq/dt = q (0, w)/2 by RK4 with a much smaller step.
struct Rigid {
  Quat q;
  Vec3 w;  // body frame
};
Rigid derivative(const Rigid& s, const Vec3& I) {
  Rigid d;
  const Vec3 L = I.cwiseProduct(s.w);
  d.w = (-s.w.cross(L)).cwiseQuotient(I);
  const Quat wq(0.0, s.w.x(), s.w.y(), s.w.z());
  d.q = s.q * wq;
  d.q.coeffs() *= 0.5;
  return d;
}
Rigid axpy(const Rigid& s, const Rigid& d, double h) {
  Rigid r;
  r.q.coeffs() = s.q.coeffs() + h * d.q.coeffs();
  r.w = s.w + h * d.w;
  return r;
}
Rigid rk4(Rigid s, const Vec3& I, double h, int steps) {
  for (int i = 0; i < steps; ++i) {
    const Rigid k1 = derivative(s, I), k2 = derivative(axpy(s, k1, h / 2), I), k3 = derivative(axpy(s, k2, h / 2), I),
                k4 = derivative(axpy(s, k3, h), I);
    s.q.coeffs() += h / 6 * (k1.q.coeffs() + 2 * k2.q.coeffs() + 2 * k3.q.coeffs() + k4.q.coeffs());
    s.w += h / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w);
    s.q.normalize();
  }
  return s;
}

TEST(Dynamics, FreeAsymmetricGrainKeepsItsAngularMomentumAndFollowsEuler) {
  std::mt19937_64 rng(7);
  const auto shape = test::paperGrain(rng);
  SimulationOptions o;
  o.dt = 2e-5;
  o.gravity = Vec3::Zero();
  o.damping = 0.0;
  Simulation sim({shape}, {material("m", 1e10, 1e5, 0.5, 2600)}, o);
  GrainSpec g;
  g.pose.q = test::randomRotation(rng);
  // Spin mostly about the middle axis: the hardest case (a tumbling, non-periodic motion).
  const Vec3 wBody(3.0, 60.0, 2.0);
  g.angularVelocity = g.pose.q * wBody;
  sim.addGrain(g);
  const Vec3 I = sim.bodies().inertia[0];
  ASSERT_GT(I.z(), I.y());
  ASSERT_GT(I.y(), I.x());
  const Vec3 L0 = g.pose.q * I.cwiseProduct(wBody);
  const double E0 = 0.5 * wBody.dot(I.cwiseProduct(wBody));
  const int n = 5000;  // 0.1 s: about one revolution
  double worstE = 0.0;
  for (int i = 0; i < n; ++i) {
    sim.step();
    const Vec3& w = sim.bodies().angularVelocity[0];
    EXPECT_EQ(sim.bodies().pose[0].t, Vec3::Zero());
    worstE = std::max(worstE, std::abs(0.5 * sim.bodies().angularMomentum[0].dot(w) - E0) / E0);
  }
  const Vec3 L = sim.bodies().angularMomentum[0];
  EXPECT_LT((L - L0).norm(), 1e-12 * L0.norm());
  EXPECT_LT(worstE, 1e-3);
  // Orientation against the fine RK4 reference at the same time (the leapfrog lags dt/2 in w only).
  const Rigid ref = rk4({g.pose.q, wBody}, I, o.dt / 20, 20 * n);
  const double angle = 2.0 * std::asin(std::min(1.0, (ref.q.conjugate() * sim.bodies().pose[0].q).vec().norm()));
  EXPECT_LT(angle, 2e-3);
  // L computed from the reference motion equals the conserved one.
  EXPECT_LT((ref.q * I.cwiseProduct(ref.w) - L0).norm(), 1e-6 * L0.norm());
}

// Several paper-sized grains thrown at each other with spin, no walls, no gravity, no damping.
TEST(Dynamics, GrainCollisionsConserveLinearAndAngularMomentum) {
  std::mt19937_64 rng(11);
  std::vector<geom::ConvexPolyhedron> shapes;
  for (int i = 0; i < 6; ++i) shapes.push_back(test::paperGrain(rng));
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  o.damping = 0.0;
  Simulation sim(shapes, {material("ballast", 1.5e10, 1.5e5, 0.6, 2600)}, o);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 6; ++i) {
    GrainSpec g;
    g.shape = i;
    const double a = i * 2.0 * 3.14159265358979 / 6;
    g.pose = {test::randomRotation(rng), Vec3(0.045 * std::cos(a), 0.045 * std::sin(a), 0.01 * u(rng))};
    g.velocity = -1.5 * g.pose.t / g.pose.t.norm() + 0.3 * Vec3(u(rng), u(rng), u(rng));
    g.angularVelocity = 30.0 * Vec3(u(rng), u(rng), u(rng));
    sim.addGrain(g);
  }
  const auto est = sim.estimateTimeStep();
  sim.setTimeStep(est.dt);
  const Vec3 p0 = test::linearMomentum(sim), j0 = test::angularMomentum(sim);
  double pScale = 0.0, jScale = 0.0;
  for (int i = 0; i < 6; ++i) {
    const Bodies& b = sim.bodies();
    pScale += b.mass[i] * b.velocity[i].norm();
    jScale += b.pose[i].t.norm() * b.mass[i] * b.velocity[i].norm() + b.angularMomentum[i].norm();
  }
  int touchingSteps = 0;
  const Vec3 v0 = sim.bodies().velocity[0];
  for (int s = 0; s < 4000; ++s) {
    sim.step();
    touchingSteps += sim.contacts().empty() ? 0 : 1;
    ASSERT_LT((test::linearMomentum(sim) - p0).norm(), 1e-12 * pScale) << "step " << s;
    ASSERT_LT((test::angularMomentum(sim) - j0).norm(), 1e-12 * jScale) << "step " << s;
  }
  EXPECT_GT(touchingSteps, 100);
  EXPECT_GT((sim.bodies().velocity[0] - v0).norm(), 0.3);  // the collisions did something
}

TEST(Dynamics, BlockedDofsKeepTheirVelocity) {
  SimulationOptions o;
  o.dt = 1e-4;
  o.damping = 0.0;
  Simulation sim({box(Vec3(0.04, 0.04, 0.04))}, {material("m", 1e10, 1e5, 0.5, 2600)}, o);
  GrainSpec g;
  g.velocity = Vec3(0.5, 0.0, 0.0);
  g.angularVelocity = Vec3(0.0, 0.0, 2.0);
  g.blocked = BlockX | BlockZ | BlockRotation;
  g.force = Vec3(0.0, 1.0, 0.0);
  sim.addGrain(g);
  for (int i = 0; i < 100; ++i) sim.step();
  const Bodies& b = sim.bodies();
  EXPECT_DOUBLE_EQ(b.velocity[0].x(), 0.5);
  EXPECT_DOUBLE_EQ(b.velocity[0].z(), 0.0);  // gravity acts on a blocked DOF: no effect
  EXPECT_NEAR(b.velocity[0].y(), 100 * 1e-4 * 1.0 / b.mass[0], 1e-12);
  EXPECT_NEAR(b.pose[0].t.x(), 0.5 * 100 * 1e-4, 1e-12);
  // Held spin about z: 0.02 rad.
  const Eigen::AngleAxisd aa(b.pose[0].q);
  EXPECT_NEAR(aa.angle(), 2.0 * 100 * 1e-4, 1e-9);
  EXPECT_NEAR(std::abs(aa.axis().z()), 1.0, 1e-9);
}

TEST(Dynamics, RemovedGrainsLeaveTheContactsAndTakeTheirEnergy) {
  SimulationOptions o;
  o.dt = 2e-7;
  o.damping = 0.0;
  o.gravity = Vec3::Zero();
  Simulation sim({box(Vec3(0.04, 0.04, 0.04))}, {material("m", 1e10, 1e5, 0.5, 2600)}, o);
  // A row of three cubes 10 um apart, the outer two moving in at 0.1 m/s.
  for (int i = 0; i < 3; ++i) {
    GrainSpec g;
    g.pose.t = Vec3(0.0, 0.0, 0.04001 * i);
    g.velocity = Vec3(0.0, 0.0, 0.1 * (1 - i));
    sim.addGrain(g);
  }
  while (sim.contacts().size() < 2 && sim.stepCount() < 10000) sim.step();
  for (int i = 0; i < 20; ++i) sim.step();
  ASSERT_EQ(sim.contacts().size(), 2u);
  EXPECT_EQ(sim.removeGrainsAbove(0.1), 1);  // grain 2 reaches 0.08 + 0.02
  EXPECT_FALSE(sim.bodies().alive[2]);
  sim.step();
  EXPECT_EQ(sim.contacts().size(), 1u);
  EXPECT_EQ(sim.measures().grains, 2);
  for (int i = 0; i < 2000; ++i) sim.step();
  const Energies& e = sim.energy();
  EXPECT_GT(e.removed, 0.3 * e.initial);
  EXPECT_LT(std::abs(e.balance()), 1e-3 * e.initial);
}

TEST(Dynamics, TimeStepEstimateUsesTheStiffestContactAndLightestGrain) {
  SimulationOptions o;
  o.dtSafety = 0.1;
  Simulation sim({box(Vec3(0.04, 0.04, 0.04)), box(Vec3(0.02, 0.02, 0.02))},
                 {material("ballast", 1.5e11, 1.5e6, 0.6, 2600), material("steel", 1.5e12, 1.5e7, 0.4, 7800)}, o);
  GrainSpec big, small;
  small.shape = 1;
  small.pose.t = Vec3(0.1, 0, 0);
  sim.addGrain(big);
  sim.addGrain(small);
  sim.addWall(test::planeWall(Vec3(0, 0, -1), Vec3::UnitZ(), 1));
  const auto e = sim.estimateTimeStep();
  // The small grain against another ballast grain (kn/2, reduced mass m/2) beats it against steel
  // (10/11 kn, mass m).
  const double m = 2600 * 0.02 * 0.02 * 0.02, k = 0.75e11 * 0.02 * 0.02;
  EXPECT_EQ(e.grain, 1);
  EXPECT_NEAR(e.critical, 2.0 * std::sqrt(0.5 * m / k), 1e-12);
  EXPECT_NEAR(e.dt, 0.1 * e.critical, 1e-15);
}

}  // namespace
}  // namespace ballast::solver
