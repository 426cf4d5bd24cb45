#include "ballast/contact/walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ballast::contact {
namespace {

using geom::Mat3;

// Outside part of the triangle (origin, p, q) relative to the disk of radius R about the origin: area and
// first moments, signed with the orientation of p -> q. The sum over the edges of a polygon gives the
// polygon's area outside the disk (the disk is star-shaped about its centre).
struct Moments2 {
  double area = 0.0, mx = 0.0, my = 0.0;
};

void addEdgeOutside(double px, double py, double qx, double qy, double R, Moments2& m) {
  const double R2 = R * R;
  if (px * px + py * py <= R2 && qx * qx + qy * qy <= R2) return;  // segment inside the (convex) disk
  const double dx = qx - px, dy = qy - py;
  const double a = dx * dx + dy * dy;
  if (!(a > 0.0)) return;
  double cuts[4] = {0.0, 0.0, 0.0, 1.0};
  int nc = 1;
  const double b = 2.0 * (px * dx + py * dy), c = px * px + py * py - R2;
  const double disc = b * b - 4.0 * a * c;
  if (disc > 0.0) {
    const double h = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double s1 = h / a, s2 = c / h;
    if (s1 > s2) std::swap(s1, s2);
    if (s1 > 0.0 && s1 < 1.0) cuts[nc++] = s1;
    if (s2 > 0.0 && s2 < 1.0) cuts[nc++] = s2;
  }
  cuts[nc++] = 1.0;
  const double R3 = R2 * R / 3.0;
  for (int k = 0; k + 1 < nc; ++k) {
    const double sa = cuts[k], sb = cuts[k + 1];
    const double sm = 0.5 * (sa + sb);
    const double mx = px + sm * dx, my = py + sm * dy;
    if (mx * mx + my * my <= R2) continue;  // this piece is inside: triangle and disk part cancel
    const double ax = px + sa * dx, ay = py + sa * dy, bx = px + sb * dx, by = py + sb * dy;
    const double tri = 0.5 * (ax * by - ay * bx);
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    const double uax = ax / la, uay = ay / la, ubx = bx / lb, uby = by / lb;
    const double angle = std::atan2(uax * uby - uay * ubx, uax * ubx + uay * uby);
    m.area += tri - 0.5 * R2 * angle;
    m.mx += tri * (ax + bx) / 3.0 - R3 * (uby - uay);
    m.my += tri * (ay + by) / 3.0 - R3 * (uax - ubx);
  }
}

constexpr double kGaussX[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                               0.9061798459386640};
constexpr double kGaussW[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                               0.2369268850561891, 0.2369268850561891};

}  // namespace

WallOverlap planeOverlap(const geom::ConvexPolyhedron& shape, const geom::Pose& pose, const Wall& wall,
                         WallWorkspace& ws) {
  // In the grain's frame the allowed side is n.x >= c.
  const Vec3 n = pose.rotateInverse(wall.normal);
  const double c = n.dot(pose.applyInverse(wall.point));
  const int nv = shape.vertexCount();
  ws.h.resize(nv);
  double minH = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nv; ++i) {
    ws.h[i] = n.dot(shape.vertices[i]) - c;
    minH = std::min(minH, ws.h[i]);
  }
  if (!(minH < 0.0)) return {};
  const Vec3 r = c * n;  // apex of the tetrahedra, on the plane
  const double* h = ws.h.data();
  double vol6 = 0.0;
  Vec3 mom = Vec3::Zero();  // sum of 6 V_tet * 4 (centroid - r)
  for (int f = 0; f < shape.faceCount(); ++f) {
    const auto face = shape.face(f);
    const int m = static_cast<int>(face.size());
    // Stream the face clipped to h < 0 and fan it from its first point.
    int count = 0;
    Vec3 first = Vec3::Zero(), prev = Vec3::Zero();
    auto emit = [&](const Vec3& p) {
      const Vec3 d = p - r;
      if (count == 0) first = d;
      else if (count >= 2) {
        const double v6 = first.dot(prev.cross(d));
        vol6 += v6;
        mom += v6 * (first + prev + d);
      }
      prev = d;
      ++count;
    };
    for (int k = 0; k < m; ++k) {
      const int i = face[k], j = face[(k + 1) % m];
      const bool inI = h[i] < 0.0, inJ = h[j] < 0.0;
      if (inI) emit(shape.vertices[i]);
      if (inI != inJ) {
        const double t = h[i] / (h[i] - h[j]);
        emit(shape.vertices[i] + t * (shape.vertices[j] - shape.vertices[i]));
      }
    }
  }
  if (!(vol6 > 0.0)) return {};
  WallOverlap o;
  o.volume = vol6 / 6.0;
  o.centroid = pose.apply(r + mom / (4.0 * vol6));
  o.normal = wall.normal;
  return o;
}

WallOverlap cylinderOverlap(const geom::ConvexPolyhedron& shape, const geom::Pose& pose, const Wall& wall,
                            WallWorkspace& ws) {
  const double R = wall.radius, R2 = R * R;
  const int nv = shape.vertexCount();
  // Coordinates relative to the axis in x, y and to the grain's centre in z, to keep round-off small.
  const Vec3 origin(wall.point.x(), wall.point.y(), pose.t.z());
  const Mat3 rot = pose.q.toRotationMatrix();
  ws.world.resize(nv);
  ws.h.resize(nv);
  bool any = false;
  for (int i = 0; i < nv; ++i) {
    const Vec3 w = rot * shape.vertices[i] + (pose.t - origin);
    ws.world[i] = w;
    ws.h[i] = w.x() * w.x() + w.y() * w.y() - R2;
    any = any || ws.h[i] > 0.0;
  }
  if (!any) return {};
  const Vec3* w = ws.world.data();

  // Only faces with a vertex outside can reach outside (faces are convex, the cylinder too). Their
  // vertex heights and the heights where their edges cross the cylinder split z into intervals on which
  // the section area outside the circle is a smooth function.
  ws.faces.clear();
  ws.breaks.clear();
  for (int f = 0; f < shape.faceCount(); ++f) {
    const auto face = shape.face(f);
    bool out = false;
    for (int v : face) out = out || ws.h[v] > 0.0;
    if (!out) continue;
    ws.faces.push_back(f);
    const int m = static_cast<int>(face.size());
    for (int k = 0; k < m; ++k) {
      const Vec3& p = w[face[k]];
      const Vec3& q = w[face[(k + 1) % m]];
      ws.breaks.push_back(p.z());
      const double dx = q.x() - p.x(), dy = q.y() - p.y();
      const double a = dx * dx + dy * dy;
      if (!(a > 0.0)) continue;
      const double b = 2.0 * (p.x() * dx + p.y() * dy), c = p.x() * p.x() + p.y() * p.y() - R2;
      const double disc = b * b - 4.0 * a * c;
      if (!(disc > 0.0)) continue;
      const double hq = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      for (double s : {hq / a, c / hq})
        if (s > 0.0 && s < 1.0) ws.breaks.push_back(p.z() + s * (q.z() - p.z()));
    }
  }
  std::sort(ws.breaks.begin(), ws.breaks.end());
  const double span = ws.breaks.back() - ws.breaks.front();
  if (!(span > 0.0)) return {};

  // Section at height z: each candidate face contributes the segment from where its boundary (counter-
  // clockwise seen from outside) goes down through z to where it comes back up, which runs counter-
  // clockwise round the section seen from +z. Between breaks no vertex height is crossed, so the two
  // edges each face is cut on, and whether each cut point is outside, are fixed on an interval: they are
  // found once at its midpoint, and faces whose segment stays inside the circle are dropped.
  auto cut = [&](const Vec3& u, const Vec3& v, double z, double& x, double& y) {
    const double t = (z - u.z()) / (v.z() - u.z());
    x = u.x() + t * (v.x() - u.x()), y = u.y() + t * (v.y() - u.y());
  };
  double vol = 0.0, mx = 0.0, my = 0.0, mz = 0.0;
  const double minLength = 1e-12 * span;
  std::vector<int>& active = ws.active;  // per face: down edge (u, v), up edge (u, v)
  for (size_t k = 0; k + 1 < ws.breaks.size(); ++k) {
    const double z0 = ws.breaks[k], z1 = ws.breaks[k + 1];
    if (!(z1 - z0 > minLength)) continue;
    const double half = 0.5 * (z1 - z0), mid = 0.5 * (z0 + z1);
    active.clear();
    for (int f : ws.faces) {
      const auto face = shape.face(f);
      const int nf = static_cast<int>(face.size());
      int e[4] = {-1, -1, -1, -1};
      for (int j = 0; j < nf; ++j) {
        const int u = face[j], v = face[(j + 1) % nf];
        const bool uBelow = w[u].z() < mid, vBelow = w[v].z() < mid;
        if (uBelow == vBelow) continue;
        if (uBelow) e[2] = u, e[3] = v;
        else e[0] = u, e[1] = v;
      }
      if (e[0] < 0 || e[2] < 0) continue;
      double px, py, qx, qy;
      cut(w[e[0]], w[e[1]], mid, px, py);
      cut(w[e[2]], w[e[3]], mid, qx, qy);
      if (px * px + py * py <= R2 && qx * qx + qy * qy <= R2) continue;
      active.insert(active.end(), e, e + 4);
    }
    if (active.empty()) continue;
    for (int g = 0; g < 5; ++g) {
      const double z = mid + half * kGaussX[g];
      Moments2 m;
      for (size_t a = 0; a < active.size(); a += 4) {
        double px, py, qx, qy;
        cut(w[active[a]], w[active[a + 1]], z, px, py);
        cut(w[active[a + 2]], w[active[a + 3]], z, qx, qy);
        addEdgeOutside(px, py, qx, qy, R, m);
      }
      const double wg = half * kGaussW[g];
      vol += wg * m.area;
      mx += wg * m.mx;
      my += wg * m.my;
      mz += wg * m.area * z;
    }
  }
  if (!(vol > 0.0)) return {};
  WallOverlap o;
  o.volume = vol;
  const Vec3 cRel(mx / vol, my / vol, mz / vol);
  o.centroid = cRel + origin;
  const double rh = std::hypot(cRel.x(), cRel.y());
  o.normal = rh > 0.0 ? Vec3(-cRel.x() / rh, -cRel.y() / rh, 0.0) : Vec3(-1.0, 0.0, 0.0);
  return o;
}

WallOverlap wallOverlap(const geom::ConvexPolyhedron& shape, const geom::Pose& pose, const Wall& wall,
                        WallWorkspace& ws) {
  return wall.kind == WallKind::Plane ? planeOverlap(shape, pose, wall, ws) : cylinderOverlap(shape, pose, wall, ws);
}

bool mayTouch(const Wall& wall, const geom::Pose& pose, double boundingRadius) {
  if (wall.kind == WallKind::Plane) return wall.normal.dot(pose.t - wall.point) < boundingRadius;
  const double rh = std::hypot(pose.t.x() - wall.point.x(), pose.t.y() - wall.point.y());
  return rh + boundingRadius > wall.radius;
}

}  // namespace ballast::contact
