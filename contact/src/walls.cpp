#include "ballast/contact/walls.hpp"

#include "ballast/geom/state_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace ballast::contact {
namespace {

using geom::Mat3;

using Moments2 = WallWorkspace::Moments;

// Delta - sin(Delta) without cancellation for small angles (the circular segment is R^2 (Delta - sin) / 2).
double angleMinusSine(double d) {
  if (std::abs(d) > 0.5) return d - std::sin(d);
  const double d2 = d * d;
  return d * d2 * (1.0 / 6 - d2 * (1.0 / 120 - d2 * (1.0 / 5040 - d2 * (1.0 / 362880 - d2 * (1.0 / 39916800)))));
}

// Outside part of the triangle (origin, p, q) relative to the disk of radius R about the origin, signed
// with the orientation of p -> q. The sum over the edges of a polygon gives the polygon's part outside
// the disk (the disk is star-shaped about its centre): each piece ab of the edge outside the circle
// adds the triangle (origin, a, b) minus the circular sector between the same rays.
//
// Triangle and sector are ~R / depth times larger than their difference, so for the area and first
// moments, which the volume is made of, the difference is written in terms that are each of its size:
// with la = R + ea, lb = R + eb the radii of a and b, D the angle between them and u the unit vector
// halfway between them,
//   area   = [(la lb - R^2) sin D - R^2 (D - sin D)] / 2,
//   moment = sin D / 3 [R u ((la lb - R^2) cos(D/2) - R^2 sin^2(D/2) / cos(D/2)) + la lb (ea a/la + eb b/lb) / 2].
// The second moments (only the centroid uses them) keep the plain difference.
void addEdgeOutside(double px, double py, double qx, double qy, double R, Moments2& m) {
  const double R2 = R * R;
  const double pp = px * px + py * py, qq = qx * qx + qy * qy;
  if (pp <= R2 && qq <= R2) return;  // segment inside the (convex) disk
  const double dx = qx - px, dy = qy - py;
  const double a = dx * dx + dy * dy;
  if (!(a > 0.0)) return;
  double cuts[4] = {0.0, 0.0, 0.0, 1.0};
  int nc = 1;
  const double b = 2.0 * (px * dx + py * dy), c = pp - R2;
  const double disc = b * b - 4.0 * a * c;
  if (disc > 0.0) {
    const double h = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double s1 = h / a, s2 = c / h;
    if (s1 > s2) std::swap(s1, s2);
    if (s1 > 0.0 && s1 < 1.0) cuts[nc++] = s1;
    if (s2 > 0.0 && s2 < 1.0) cuts[nc++] = s2;
  }
  cuts[nc++] = 1.0;
  const double R4 = R2 * R2 / 8.0;
  for (int k = 0; k + 1 < nc; ++k) {
    const double sa = cuts[k], sb = cuts[k + 1];
    const double sm = 0.5 * (sa + sb);
    const double mx = px + sm * dx, my = py + sm * dy;
    if (mx * mx + my * my <= R2) continue;  // this piece is inside: triangle and disk part cancel
    const double ax = px + sa * dx, ay = py + sa * dy, bx = px + sb * dx, by = py + sb * dy;
    // An end at a cut lies on the circle: its radius is R and its excess zero.
    double la = R, lb = R, ea = 0.0, eb = 0.0;
    if (k == 0) la = std::sqrt(pp), ea = (pp - R2) / (la + R);
    if (k + 2 == nc) lb = std::sqrt(qq), eb = (qq - R2) / (lb + R);
    const double ca = ax / la, sna = ay / la, cb = bx / lb, snb = by / lb;
    const double sinD = ca * snb - sna * cb, cosD = ca * cb + sna * snb;
    const double angle = std::atan2(sinD, cosD);
    const double lab = la * lb, excess = ea * lb + R * eb;  // la lb - R^2
    const double c2 = std::sqrt(0.5 * (1.0 + cosD)), s2 = sinD / (2.0 * c2);
    const double ux = (ca + cb) / (2.0 * c2), uy = (sna + snb) / (2.0 * c2);
    const double radial = R * (excess * c2 - R2 * s2 * s2 / c2);
    m.a += 0.5 * (excess * sinD - R2 * angleMinusSine(angle));
    m.mx += sinD / 3.0 * (radial * ux + 0.5 * lab * (ea * ca + eb * cb));
    m.my += sinD / 3.0 * (radial * uy + 0.5 * lab * (ea * sna + eb * snb));
    const double tri = 0.5 * (ax * by - ay * bx);
    const double t6 = tri / 6.0, t12 = tri / 12.0, cs = cb * snb - ca * sna;
    m.xx += t6 * (ax * ax + ax * bx + bx * bx) - R4 * (angle + cs);
    m.xy += t12 * (2.0 * ax * ay + ax * by + bx * ay + 2.0 * bx * by) - R4 * (snb * snb - sna * sna);
    m.yy += t6 * (ay * ay + ay * by + by * by) - R4 * (angle - cs);
  }
}

// Faces this steep contribute at most |n_z| * area * height (below 1e-12 m^3 for paper grains) while
// their projection, a sliver, would amplify round-off by 1 / |n_z|: they are left out.
constexpr double kSteepFace = 1e-7;

// Area of the part of a (nearly) vertical face outside the cylinder of radius R about the z axis: the
// face lies in a vertical plane, which cuts the disk in a chord; the part outside is the polygon beyond
// the chord's ends, along the horizontal direction in the face. Each side is a half-plane clip, its
// area summed by the shoelace formula as the clipped polygon is streamed.
double steepFaceOutside(std::span<const geom::ShapeIndex> face, const Vec3* w, const Vec3& n, double R) {
  const double nh = std::hypot(n.x(), n.y());
  const double ux = -n.y() / nh, uy = n.x() / nh;  // horizontal, in the face
  const Vec3& p0 = w[face[0]];
  const double d = (n.x() * p0.x() + n.y() * p0.y()) / nh;  // the plane's distance from the axis
  const double half = std::abs(d) < R ? std::sqrt((R - d) * (R + d)) : 0.0;
  const int m = static_cast<int>(face.size());
  double total = 0.0;
  for (double side : {1.0, -1.0}) {
    // Keep side * s > half, with s the coordinate along u.
    double twice = 0.0, fs = 0.0, fz = 0.0, ps = 0.0, pz = 0.0;
    int count = 0;
    auto emit = [&](double s, double z) {
      if (count == 0) fs = s, fz = z;
      else twice += ps * z - s * pz;
      ps = s, pz = z, ++count;
    };
    for (int k = 0; k < m; ++k) {
      const Vec3& a = w[face[k]];
      const Vec3& b = w[face[(k + 1) % m]];
      const double sa = ux * a.x() + uy * a.y(), sb = ux * b.x() + uy * b.y();
      const double da = side * sa - half, db = side * sb - half;
      if (da > 0.0) emit(sa, a.z());
      if ((da > 0.0) != (db > 0.0)) {
        const double t = da / (da - db);
        emit(sa + t * (sb - sa), a.z() + t * (b.z() - a.z()));
      }
    }
    if (count >= 3) total += std::abs(0.5 * (twice + ps * fz - fs * pz));
  }
  return total;
}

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
  Vec3 mom = Vec3::Zero();   // sum of 6 V_tet * 4 (centroid - r)
  Vec3 area2 = Vec3::Zero(); // twice the summed area vectors of the clipped faces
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
        area2 += (prev - first).cross(d - first);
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
  const Vec3 centroid = r + mom / (4.0 * vol6);
  o.centroid = pose.apply(centroid);
  o.normal = wall.normal;
  o.capDepth = std::max(0.0, c - n.dot(centroid));
  o.area = std::max(0.0, -0.5 * n.dot(area2));  // the cap closes the clipped faces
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
  ws.outside.resize(nv);
  bool any = false;
  for (int i = 0; i < nv; ++i) {
    const Vec3 w = rot * shape.vertices[i] + (pose.t - origin);
    ws.world[i] = w;
    const bool out = w.x() * w.x() + w.y() * w.y() > R2;
    ws.outside[i] = out;
    any = any || out;
  }
  if (!any) return {};  // a convex grain with every vertex inside the (convex) cylinder is inside
  const Vec3* w = ws.world.data();

  // Divergence theorem with F = (0, 0, z), which is tangent to the cylinder: the volume outside is the
  // sum over the faces of n_z * (integral of z over the face's part outside the cylinder), i.e. the
  // integral over the face's projection on the xy plane, outside the disk, of the face's height z(x, y)
  // (signed: + for faces looking up, - for faces looking down, which is the orientation of the projected
  // polygon). z(x, y) is linear, so the first moments of the volume (F = (0, 0, xz), (0, 0, yz),
  // (0, 0, z^2/2)) need the projected regions' area, first and second moments: exact (triangles minus
  // circular sectors, addEdgeOutside). Exact in every position: nothing depends on the angle round the
  // axis, so no facets. A face with all its vertices inside projects inside the disk and adds nothing;
  // each edge with an end outside is evaluated once, for its two faces with opposite signs.
  const int nf = shape.faceCount();
  ws.face.resize(nf);
  ws.touched.clear();
  for (const geom::Edge& e : shape.edges) {
    if (!ws.outside[e.v0] && !ws.outside[e.v1]) continue;
    Moments2 m;
    addEdgeOutside(w[e.v0].x(), w[e.v0].y(), w[e.v1].x(), w[e.v1].y(), R, m);
    for (int side = 0; side < 2; ++side) {
      const int f = side == 0 ? e.f0 : e.f1;  // f0 runs v0 -> v1, f1 the other way
      const double sign = side == 0 ? 1.0 : -1.0;
      if (std::find(ws.touched.begin(), ws.touched.end(), f) == ws.touched.end()) {
        ws.touched.push_back(f);
        ws.face[f] = {};
      }
      Moments2& s = ws.face[static_cast<size_t>(f)];
      s.a += sign * m.a, s.mx += sign * m.mx, s.my += sign * m.my;
      s.xx += sign * m.xx, s.xy += sign * m.xy, s.yy += sign * m.yy;
    }
  }
  double vol = 0.0, mx = 0.0, my = 0.0, mz = 0.0, terms = 0.0;
  Vec3 outsideArea = Vec3::Zero();  // sum of the area vectors of the faces' parts outside
  for (int f : ws.touched) {
    const Vec3 n = rot * shape.planes[f].n;
    if (!(std::abs(n.z()) > kSteepFace)) {
      outsideArea += steepFaceOutside(shape.face(f), w, n, R) * n;
      continue;
    }
    outsideArea += (ws.face[f].a / n.z()) * n;  // the projection shrinks the area by |n_z|, signed as n_z
    // The face's height over (x, y): z = c0 + gx x + gy y, through its first vertex.
    const Vec3& p = w[shape.face(f)[0]];
    const double gx = -n.x() / n.z(), gy = -n.y() / n.z();
    const double c0 = p.z() - gx * p.x() - gy * p.y();
    const Moments2& s = ws.face[f];
    const double lin = gx * s.mx + gy * s.my;                                          // int (gx x + gy y)
    const double quad = gx * gx * s.xx + 2.0 * gx * gy * s.xy + gy * gy * s.yy;          // int (gx x + gy y)^2
    vol += c0 * s.a + lin;
    terms += std::abs(c0 * s.a) + std::abs(lin);
    mx += c0 * s.mx + gx * s.xx + gy * s.xy;
    my += c0 * s.my + gx * s.xy + gy * s.yy;
    mz += 0.5 * (c0 * c0 * s.a + 2.0 * c0 * lin + quad);
  }
  if (!(vol > 0.0)) return {};
  WallOverlap o;
  o.volume = vol;
  Vec3 cRel(mx / vol, my / vol, mz / vol);
  // The sums cancel down to `vol` from terms of size `terms` (a steep face: a large slope times a thin
  // projected strip), and the first moments lose as many digits. For a sliver (vol below 1e-9 of the
  // terms), or a centroid not even in the grain's bounding sphere, take the mean of the vertices
  // outside weighted by how far out they are: the sliver lies within its depth of them. (Without this
  // a 1e-7 m sliver once put the centroid 6e8 m away and its torque spun the grain up to 4000 rad/s.)
  const Vec3 centre = rot * shape.center + (pose.t - origin);
  if (!(vol > 1e-9 * terms) || !((cRel - centre).norm() <= shape.radius)) {
    Vec3 sum = Vec3::Zero();
    double weight = 0.0;
    for (int i = 0; i < nv; ++i) {
      if (!ws.outside[i]) continue;
      const double out = std::hypot(w[i].x(), w[i].y()) - R;
      sum += out * w[i];
      weight += out;
    }
    cRel = sum / weight;  // weight > 0: some vertex is outside
  }
  o.centroid = cRel + origin;
  const double rh = std::hypot(cRel.x(), cRel.y());
  o.normal = rh > 0.0 ? Vec3(-cRel.x() / rh, -cRel.y() / rh, 0.0) : Vec3(-1.0, 0.0, 0.0);
  // The patch of cylinder inside the grain closes the faces' outside parts; its area vector looks inwards.
  o.area = std::max(0.0, -o.normal.dot(outsideArea));
  return o;
}

void reserveLike(WallWorkspace& ws, const WallWorkspace& like) {
  auto grow = [](auto& v, const auto& l) {
    if (v.capacity() < l.capacity()) v.reserve(l.capacity());
  };
  grow(ws.world, like.world);
  grow(ws.h, like.h);
  grow(ws.outside, like.outside);
  grow(ws.face, like.face);
  grow(ws.touched, like.touched);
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

void saveWall(ByteWriter& w, const Wall& wall) {
  w.put(static_cast<std::uint8_t>(wall.kind));
  geom::save(w, wall.point);
  geom::save(w, wall.normal);
  w.put(wall.radius);
  w.put(wall.material);
}

Wall restoreWall(ByteReader& r) {
  Wall w;
  w.kind = r.getEnum<WallKind>("wall kind", 1);
  w.point = geom::restoreVec3(r, "wall");
  w.normal = geom::restoreVec3(r, "wall");
  w.radius = r.get<double>("wall");
  w.material = r.get<int>("wall");
  return w;
}

}  // namespace ballast::contact
