#include "ballast/contact/walls.hpp"
#include "ballast/geom/intersection.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace ballast::contact {
namespace {

using test::box;
using test::paperGrain;

TEST(PlaneWall, CubeRestingOnTheFloorCutsASlab) {
  const double a = 0.04, depth = 0.0013;
  const auto cube = box(Vec3::Constant(-a / 2), Vec3::Constant(a / 2));
  // Rotated about the vertical: the cut is still a slab a x a x depth.
  const geom::Pose pose{geom::Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ())), Vec3(0.3, -0.2, a / 2 - depth)};
  WallWorkspace ws;
  const WallOverlap o = planeOverlap(cube, pose, Wall::plane(Vec3::Zero(), Vec3::UnitZ()), ws);
  EXPECT_NEAR(o.volume, a * a * depth, 1e-12 * a * a * a);
  EXPECT_NEAR((o.centroid - Vec3(0.3, -0.2, -depth / 2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(o.normal, Vec3::UnitZ());
  EXPECT_NEAR(o.area, a * a, 1e-14 * a * a);  // the cap: the cube's cross-section
  // Lifted clear of the floor: nothing.
  const geom::Pose up{pose.q, Vec3(0.3, -0.2, a / 2 + 1e-9)};
  EXPECT_EQ(planeOverlap(cube, up, Wall::plane(Vec3::Zero(), Vec3::UnitZ()), ws).volume, 0.0);
}

TEST(PlaneWall, TetrahedronCornerCutIsASimilarTetrahedron) {
  const double L = 0.04, s = 0.011;
  const auto tet = geom::convexHull(std::vector<Vec3>{Vec3::Zero(), Vec3(L, 0, 0), Vec3(0, L, 0), Vec3(0, 0, L)});
  // Domain x + y + z >= s: the corner at the origin sticks out, volume s^3/6, centroid s/4 (1,1,1).
  const Wall wall = Wall::plane(Vec3::Constant(s / 3), Vec3::Ones());
  const geom::Pose pose{geom::Quat(Eigen::AngleAxisd(1.1, Vec3(0.3, -0.5, 0.8).normalized())), Vec3(0.1, 0.2, 0.3)};
  // Move the wall with the grain so the analytic answer stays in the grain's frame.
  const Wall moved = Wall::plane(pose.apply(wall.point), pose.rotate(wall.normal));
  WallWorkspace ws;
  const WallOverlap o = planeOverlap(tet, pose, moved, ws);
  EXPECT_NEAR(o.volume, s * s * s / 6, 1e-12 * L * L * L);
  EXPECT_NEAR((o.centroid - pose.apply(Vec3::Constant(s / 4))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((o.normal - moved.normal).norm(), 0.0, 1e-15);
  EXPECT_NEAR(o.area, std::sqrt(3.0) / 2 * s * s, 1e-14 * s * s);  // the cut: an equilateral triangle of side s sqrt(2)
}

TEST(PlaneWall, RandomGrainsAgreeWithTheIntersectionKernel) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  WallWorkspace ws;
  // The outside half-space as a big box whose top face is the plane.
  const auto slab = box(Vec3(-1, -1, -2), Vec3(1, 1, 0));
  for (int k = 0; k < 50; ++k) {
    const auto g = paperGrain(rng);
    const geom::Pose pose{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng)) * 0.02};
    const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 p = 0.01 * u(rng) * n;
    const Wall wall = Wall::plane(p, n);
    const WallOverlap o = planeOverlap(g, pose, wall, ws);
    // Pose of the slab: its +z maps to n, its origin to p.
    const geom::Pose slabPose{geom::Quat::FromTwoVectors(Vec3::UnitZ(), n), p};
    const geom::Intersection x = geom::intersect(slab, slabPose, g, pose);
    EXPECT_NEAR(o.volume, x.volume, 1e-10 * geom::massProperties(g).volume) << k;
    if (x.volume > 1e-12) {
      EXPECT_NEAR((o.centroid - x.centroid).norm(), 0.0, 1e-9) << k;
      // The kernel's normal is the plane's (its boundary is the cut), so its projected area is the cap's.
      EXPECT_NEAR(o.area, x.projectedArea, 1e-10 * x.projectedArea) << k;
    }
  }
}

// Fine midpoint quadrature of the volume outside the cylinder in cylindrical coordinates: each ray
// from the axis at (theta, z) meets the grain in [rin, rout]; the part beyond R contributes
// (rout^2 - max(rin, R)^2) / 2 dtheta dz. Independent of the slicing in the code under test.
struct Reference {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
};
Reference rayQuadrature(const geom::ConvexPolyhedron& g, const geom::Pose& pose, double R, int n) {
  const auto world = geom::transformed(g, pose);
  // Every ray through the outside part leaves the grain through a face with a vertex outside: the
  // first grid spans the (theta, z) box of those faces' vertices.
  double t0 = 1e9, t1 = -1e9, z0 = 1e9, z1 = -1e9;
  for (int f = 0; f < world.faceCount(); ++f) {
    bool out = false;
    for (int i : world.face(f)) out = out || world.vertices[i].head<2>().norm() > R;
    if (!out) continue;
    for (int i : world.face(f)) {
      const Vec3& v = world.vertices[i];
      const double t = std::atan2(v.y(), v.x());
      t0 = std::min(t0, t), t1 = std::max(t1, t), z0 = std::min(z0, v.z()), z1 = std::max(z1, v.z());
    }
  }
  Reference ref;
  // Two passes: a coarse grid finds the cells with an outside part, the fine grid covers their box
  // grown by two coarse cells.
  for (int pass = 0; pass < 2; ++pass) {
    const int m = pass == 0 ? 200 : n;
    const double dt = (t1 - t0) / m, dz = (z1 - z0) / m;
    double vol = 0, mx = 0, my = 0, mz = 0;
    int i0 = m, i1 = -1, j0 = m, j1 = -1;
    for (int i = 0; i < m; ++i) {
      const double t = t0 + (i + 0.5) * dt, c = std::cos(t), s = std::sin(t);
      for (int j = 0; j < m; ++j) {
        const double z = z0 + (j + 0.5) * dz;
        double rin = 0.0, rout = 1e9;
        for (const geom::Plane& pl : world.planes) {
          const double a = pl.n.x() * c + pl.n.y() * s, b = pl.d - pl.n.z() * z;  // a r <= b
          if (a > 0) rout = std::min(rout, b / a);
          else if (a < 0) rin = std::max(rin, b / a);
          else if (b < 0) rout = -1.0;
        }
        const double ra = std::max(rin, R);
        if (rout <= ra) continue;
        i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
        const double w = dt * dz;
        const double v = 0.5 * (rout * rout - ra * ra) * w;
        const double mom = (rout * rout * rout - ra * ra * ra) / 3.0 * w;
        vol += v, mx += mom * c, my += mom * s, mz += v * z;
      }
    }
    ref = {vol, Vec3(mx, my, mz) / vol};
    if (pass == 0) {
      const double nt0 = t0 + (i0 - 2) * dt, nt1 = t0 + (i1 + 3) * dt;
      const double nz0 = z0 + (j0 - 2) * dz, nz1 = z0 + (j1 + 3) * dz;
      t0 = nt0, t1 = nt1, z0 = nz0, z1 = nz1;
    }
  }
  return ref;
}

// Places the grain at polar angle phi so that its farthest point is at radius R + depth.
geom::Pose pressedAgainst(const geom::ConvexPolyhedron& g, const geom::Quat& q, double phi, double z, double R,
                          double depth) {
  const Vec3 dir(std::cos(phi), std::sin(phi), 0.0);
  double lo = 0.0, hi = R + depth;
  for (int it = 0; it < 100; ++it) {
    const double rho = 0.5 * (lo + hi);
    double far = 0.0;
    for (const Vec3& v : g.vertices) far = std::max(far, (q * v + rho * dir).head<2>().norm());
    (far > R + depth ? hi : lo) = rho;
  }
  return {q, 0.5 * (lo + hi) * dir + Vec3(0, 0, z)};
}

TEST(CylinderWall, BoxAgainstTheWallMatchesTheAnalyticArea) {
  const double R = 0.15, x0 = 0.12, x1 = 0.152, y0 = -0.02, y1 = 0.015, h = 0.03;
  const auto b = box(Vec3(x0, y0, 0), Vec3(x1, y1, h));
  // Row y: outside from sqrt(R^2 - y^2) to x1 (x0 is inside the circle on every row).
  auto F = [&](double y) { return 0.5 * (y * std::sqrt(R * R - y * y) + R * R * std::asin(y / R)); };
  const double exact = h * (x1 * (y1 - y0) - (F(y1) - F(y0)));
  WallWorkspace ws;
  const WallOverlap o = cylinderOverlap(b, {}, Wall::cylinder(Vec3::Zero(), R), ws);
  EXPECT_NEAR(o.volume / exact, 1.0, 1e-9);
  EXPECT_NEAR(o.centroid.z(), h / 2, 1e-12);
  EXPECT_GT(o.centroid.x(), std::sqrt(R * R - y1 * y1));
  EXPECT_NEAR(o.normal.dot(-Vec3(o.centroid.x(), o.centroid.y(), 0).normalized()), 1.0, 1e-12);  // inward, radial
}

TEST(CylinderWall, TheProjectedAreaIsThePatchOfCylinderInsideTheGrain) {
  // A radial box, 40 x 30 mm across, reaching through the wall all over its cross-section: the patch of
  // cylinder inside it projects onto the cross-section, whatever the box's turn about the radius (the
  // centroid stays on the x axis, so the normal is -x). Turn 0 has vertical faces (the steep path);
  // any other turn has none.
  const double R = 0.15;
  const auto b = box(Vec3(0.12, -0.02, -0.015), Vec3(0.152, 0.02, 0.015));
  WallWorkspace ws;
  for (double turn : {0.0, 0.3, 1.0, -2.2}) {
    const geom::Pose pose{geom::Quat(Eigen::AngleAxisd(turn, Vec3::UnitX())), Vec3::Zero()};
    const WallOverlap o = cylinderOverlap(b, pose, Wall::cylinder(Vec3::Zero(), R), ws);
    ASSERT_GT(o.volume, 0.0);
    EXPECT_NEAR((o.normal + Vec3::UnitX()).norm(), 0.0, 1e-12) << turn;
    EXPECT_NEAR(o.area, 0.04 * 0.03, 1e-12 * 0.04 * 0.03) << turn;
  }
  // Off the x axis the patch's projection is R h (sin(t1 - phi) - sin(t0 - phi)) for a patch between
  // polar angles t0 and t1 and a normal at angle phi + pi.
  const auto c = box(Vec3(0.12, -0.02, 0.0), Vec3(0.152, 0.015, 0.03));
  const WallOverlap o = cylinderOverlap(c, {}, Wall::cylinder(Vec3::Zero(), R), ws);
  const double phi = std::atan2(-o.normal.y(), -o.normal.x()), t0 = std::asin(-0.02 / R), t1 = std::asin(0.015 / R);
  EXPECT_NEAR(o.area, R * 0.03 * (std::sin(t1 - phi) - std::sin(t0 - phi)), 1e-12 * 0.035 * 0.03);
  // Paper grains pressed 0.1-3 mm into the wall: the area is the volume's growth as the grain moves
  // along -normal, by central difference.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Wall wall = Wall::cylinder(Vec3::Zero(), R);
  double worst = 0.0;
  for (int k = 0; k < 60; ++k) {
    const auto g = paperGrain(rng);
    const geom::Pose pose = pressedAgainst(g, test::randomRotation(rng), 6.3 * u(rng), 0.1 * u(rng), R, 1e-4 + 3e-3 * u(rng));
    const WallOverlap w = cylinderOverlap(g, pose, wall, ws);
    ASSERT_GT(w.volume, 0.0);
    const double h = 1e-8;
    const double in = cylinderOverlap(g, {pose.q, pose.t - h * w.normal}, wall, ws).volume;
    const double out = cylinderOverlap(g, {pose.q, pose.t + h * w.normal}, wall, ws).volume;
    const double ref = (in - out) / (2 * h);
    worst = std::max(worst, std::abs(w.area - ref) / ref);
    EXPECT_NEAR(w.area, ref, 1e-5 * ref) << k;
  }
  std::printf("cylinder: projected area vs the volume's central difference over 60 grains: worst rel %.3g\n", worst);
}

TEST(CylinderWall, PaperGrainsWithinHalfAPercentOfFineQuadrature) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const double R = 0.15;
  WallWorkspace ws;
  double worstVolume = 0.0, worstCentroid = 0.0;
  for (int k = 0; k < 6; ++k) {
    const auto g = paperGrain(rng);
    const geom::Quat q = test::randomRotation(rng);
    for (double depth : {0.0002, 0.001, 0.004}) {
      const geom::Pose pose = pressedAgainst(g, q, angle(rng), 0.05, R, depth);
      const WallOverlap o = cylinderOverlap(g, pose, Wall::cylinder(Vec3(0, 0, 0.3), R), ws);
      const Reference ref = rayQuadrature(g, pose, R, 1500);
      const double err = std::abs(o.volume / ref.volume - 1.0);
      const double cerr = (o.centroid - ref.centroid).norm();
      worstVolume = std::max(worstVolume, err);
      worstCentroid = std::max(worstCentroid, cerr);
      EXPECT_LT(err, 0.005) << "grain " << k << " depth " << depth;  // the requirement
      EXPECT_LT(err, 5e-4) << "grain " << k << " depth " << depth;   // what it achieves
      EXPECT_LT(cerr, 1e-5) << "grain " << k << " depth " << depth;
    }
  }
  std::printf("cylinder overlap vs 1500^2 ray quadrature: max relative volume difference %.2e, centroid %.2e m\n",
              worstVolume, worstCentroid);
}

TEST(CylinderWall, SmoothAsTheGrainSlidesRoundAndIntoTheWall) {
  std::mt19937_64 rng(9);
  const auto g = paperGrain(rng);
  const geom::Quat q = test::randomRotation(rng);
  const double R = 0.15;
  const Wall wall = Wall::cylinder(Vec3::Zero(), R);
  WallWorkspace ws;
  const geom::Pose pose = pressedAgainst(g, q, 0.3, 0.0, R, 0.002);
  const WallOverlap ref = cylinderOverlap(g, pose, wall, ws);
  ASSERT_GT(ref.volume, 0.0);
  // Rolling the grain round the axis (no facets): the same volume at every angle, the normal radial.
  for (int k = 1; k <= 360; ++k) {
    const geom::Quat turn(Eigen::AngleAxisd(0.0174533 * k + 1e-4 * k, Vec3::UnitZ()));
    const geom::Pose p{turn * pose.q, turn * pose.t + Vec3(0, 0, 1e-4 * k)};
    const WallOverlap o = cylinderOverlap(g, p, wall, ws);
    ASSERT_NEAR(o.volume / ref.volume, 1.0, 1e-12) << k;
    const Vec3 radial = Vec3(o.centroid.x(), o.centroid.y(), 0).normalized();
    ASSERT_NEAR(o.normal.dot(-radial), 1.0, 1e-12) << k;
  }
  // Pushing it in: dV/ddepth is the area of the grain on the cylinder, continuous, so successive
  // differences change little.
  const Vec3 dir(std::cos(0.3), std::sin(0.3), 0);
  double prevV = 0, prevD = -1;
  for (int k = 0; k <= 400; ++k) {
    const geom::Pose p{pose.q, pose.t + 1e-5 * k * dir};
    const double v = cylinderOverlap(g, p, wall, ws).volume;
    if (k > 0) {
      const double d = v - prevV;
      ASSERT_GT(d, 0.0) << k;
      if (prevD > 0) {
        ASSERT_NEAR(d / prevD, 1.0, 0.02) << k;
      }
      prevD = d;
    }
    prevV = v;
  }
}

// The exact volume outside the cylinder lies between the volumes outside an inscribed and a
// circumscribed polygonal prism (the grain's volume minus its intersection with each, by geom's
// independent kernel). Over the grain's angular range the polygons have 200 sides, so the bounds are
// ~6e-8 m of sagitta apart: this checks the method is exact, not merely within 0.5 %, from 10 um
// to 2 mm of penetration.
TEST(CylinderWall, ExactBetweenInscribedAndCircumscribedPrisms) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const double R = 0.15;
  const int sides = 200;  // geom::convexHull gets very slow beyond a few hundred points
  WallWorkspace ws;
  double worst = 0.0, widest = 0.0;
  for (int k = 0; k < 4; ++k) {
    const auto g = paperGrain(rng);
    const double vg = geom::massProperties(g).volume;
    const geom::Quat q = test::randomRotation(rng);
    for (double depth : {1e-5, 1e-4, 5e-4, 2e-3}) {
      const double phi = angle(rng);
      const geom::Pose pose = pressedAgainst(g, q, phi, 0.01, R, depth);
      const WallOverlap o = cylinderOverlap(g, pose, Wall::cylinder(Vec3::Zero(), R), ws);
      // A wedge from the axis covering the grain's angular range, closed by the polygon.
      double w = 0.0;
      for (const Vec3& v : g.vertices) {
        const Vec3 x = pose.apply(v);
        w = std::max(w, std::abs(std::remainder(std::atan2(x.y(), x.x()) - phi, 2 * std::numbers::pi)));
      }
      w += 1e-3;
      const double step = 2 * w / sides;
      auto prism = [&](bool outer) {
        std::vector<Vec3> pts;
        auto add = [&](double r, double t) {
          for (double z : {-0.1, 0.1}) pts.emplace_back(r * std::cos(t), r * std::sin(t), z);
        };
        add(0.0, 0.0);
        add(R, phi - w), add(R, phi + w);
        for (int i = 0; i < sides; ++i) {
          if (outer) add(R / std::cos(step / 2), phi - w + (i + 0.5) * step);  // tangents' corners
          else if (i > 0) add(R, phi - w + i * step);
        }
        return geom::convexHull(pts);
      };
      const double inner = geom::intersect(prism(false), {}, g, pose).volume;
      const double outer = geom::intersect(prism(true), {}, g, pose).volume;
      const double hi = vg - inner, lo = vg - outer;
      ASSERT_GT(o.volume, 0.0) << k << " " << depth;
      const double slack = 1e-12 * vg;  // round-off of the subtraction
      EXPECT_GE(o.volume, lo - slack) << "grain " << k << " depth " << depth;
      EXPECT_LE(o.volume, hi + slack) << "grain " << k << " depth " << depth;
      worst = std::max(worst, std::abs(o.volume - 0.5 * (lo + hi)) / o.volume);
      widest = std::max(widest, (hi - lo) / o.volume);
    }
  }
  std::printf("cylinder overlap vs 200-gon prism bounds: bounds %.1e apart (relative), |V - midpoint| <= %.1e V\n",
              widest, worst);
}

TEST(CylinderWall, ExactlyZeroInsideAndNoAllocationOnceWarm) {
  std::mt19937_64 rng(33);
  const double R = 0.15;
  const Wall wall = Wall::cylinder(Vec3(0.01, -0.02, 0.0), R);
  WallWorkspace ws;
  std::vector<geom::ConvexPolyhedron> grains;
  std::vector<geom::Pose> poses;
  for (int k = 0; k < 20; ++k) {
    grains.push_back(paperGrain(rng));
    const geom::Pose p = pressedAgainst(grains.back(), test::randomRotation(rng), 0.3 * k, 0.0, R, 1e-3);
    poses.push_back({p.q, p.t + wall.point});
  }
  for (size_t k = 0; k < grains.size(); ++k) ASSERT_GT(cylinderOverlap(grains[k], poses[k], wall, ws).volume, 0.0);
  // Warm: the scratch buffers keep their storage (nothing else in the routine allocates).
  const void* bufs[5] = {ws.world.data(), ws.h.data(), ws.outside.data(), ws.face.data(), ws.touched.data()};
  for (int pass = 0; pass < 3; ++pass)
    for (size_t k = 0; k < grains.size(); ++k) {
      const geom::Pose in = pressedAgainst(grains[k], poses[k].q, 0.3 * static_cast<double>(k), 0.0, R, -1e-9);
      const WallOverlap o = cylinderOverlap(grains[k], {in.q, in.t + wall.point}, wall, ws);
      EXPECT_EQ(o.volume, 0.0);  // 1 nm inside: exactly nothing
      EXPECT_EQ(o.centroid, Vec3::Zero());
      EXPECT_GT(cylinderOverlap(grains[k], poses[k], wall, ws).volume, 0.0);
    }
  const void* after[5] = {ws.world.data(), ws.h.data(), ws.outside.data(), ws.face.data(), ws.touched.data()};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(bufs[i], after[i]) << i;
}

// Rotation invariance over many grains and depths from 10 um to 2 mm. Turning the grain rounds its
// vertex coordinates differently, which moves the surface by ~eps R and so changes V by ~eps R / depth
// relative (three times that for a vertex poking out, V ~ depth^3): the bound is in those units. A
// nearly vertical face amplifies round-off by ~1 / |n_z| (its projection is a sliver, its height over it
// steep): one face here has |n_z| = 3e-4 and makes the worst case ~500 units, 1.4e-11 relative at 1 mm.
TEST(CylinderWall, InvariantUnderRotationAboutTheAxisForManyGrains) {
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const double R = 0.15, eps = std::numeric_limits<double>::epsilon();
  const Wall wall = Wall::cylinder(Vec3::Zero(), R);
  WallWorkspace ws;
  double worst = 0.0;  // in units of eps R / depth
  for (int k = 0; k < 30; ++k) {
    const auto g = paperGrain(rng);
    const double depth = std::pow(10.0, -5.0 + 2.3 * (k % 10) / 9.0);  // 10 um .. 2 mm
    const geom::Pose pose = pressedAgainst(g, test::randomRotation(rng), angle(rng), 0.0, R, depth);
    const double v0 = cylinderOverlap(g, pose, wall, ws).volume;
    ASSERT_GT(v0, 0.0);
    for (int j = 0; j < 20; ++j) {
      const geom::Quat turn(Eigen::AngleAxisd(angle(rng), Vec3::UnitZ()));
      const double v = cylinderOverlap(g, {turn * pose.q, turn * pose.t}, wall, ws).volume;
      worst = std::max(worst, std::abs(v / v0 - 1.0) / (eps * R / depth));
    }
  }
  EXPECT_LT(worst, 2000.0);
  std::printf("cylinder overlap under rotation about the axis: max relative change %.1f eps R / depth\n", worst);
}


// A grain that only just pokes out (a vertex 1e-12 to 1e-7 m beyond the wall: the stiff oedometer's
// resting contacts) at any orientation: the centroid of the sliver stays at the poking vertex, not
// wherever the cancellation of the first moments put it (once 6e8 m away, a torque of 4e5 N m that
// spun a grain up to 4000 rad/s and blew the deposition apart).
TEST(CylinderWall, SliverOverlapsKeepTheirCentroidAtTheGrain) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  const double R = 0.15;
  WallWorkspace ws;
  double worst = 0.0;
  int count = 0;
  for (int k = 0; k < 300; ++k) {
    const auto g = paperGrain(rng);
    const geom::Quat q = test::randomRotation(rng);
    for (double depth : {1e-7, 1e-9, 1e-10, 1e-11, 1e-12}) {
      const geom::Pose pose = pressedAgainst(g, q, angle(rng), 0.05, R, depth);
      const WallOverlap o = cylinderOverlap(g, pose, Wall::cylinder(Vec3::Zero(), R), ws);
      if (!(o.volume > 0.0)) continue;
      ++count;
      // The deepest vertex: the sliver lies within `depth` of it (and within the grain).
      Vec3 deepest = Vec3::Zero();
      double far = -1.0;
      for (const Vec3& v : g.vertices) {
        const Vec3 w = pose.apply(v);
        if (w.head<2>().norm() > far) far = w.head<2>().norm(), deepest = w;
      }
      const double d = (o.centroid - deepest).norm();
      worst = std::max(worst, d);
      ASSERT_LT(d, 1e-3) << "grain " << k << " depth " << depth << ": centroid " << o.centroid.transpose();
      EXPECT_NEAR(o.normal.norm(), 1.0, 1e-12);
      EXPECT_LT(o.normal.dot(Vec3(deepest.x(), deepest.y(), 0).normalized()), -0.99);
    }
  }
  EXPECT_GT(count, 1000);
  std::printf("sliver overlaps: %d, centroid at most %.2e m from the deepest vertex\n", count, worst);
}

}  // namespace
}  // namespace ballast::contact
