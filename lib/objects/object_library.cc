#include "objects/object_library.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "core/number.h"
#include "core/pose.h"
#include "geometry/convex_hull.h"
#include "geometry/mesh_io.h"
#include "geometry/surface_nets.h"

namespace graspsynth {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// ---- Signed distance building blocks (negative inside) ----

// A capped cylinder about the z axis, z in [z0, z1].
double CylinderSdf(const Vector3d& p, double radius, double z0, double z1) {
  const Vector2d q(std::hypot(p.x(), p.y()) - radius, std::abs(p.z() - 0.5 * (z0 + z1)) - 0.5 * (z1 - z0));
  return q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0);
}

// A torus in the x–z plane (its axis along y) centred at c, major radius a, minor radius b.
double TorusXzSdf(const Vector3d& p, const Vector3d& c, double a, double b) {
  const Vector3d d = p - c;
  return Vector2d(std::hypot(d.x(), d.z()) - a, d.y()).norm() - b;
}

// An ellipsoid (approximate distance, exact sign) centred at c with radii r, rotated by R.
double EllipsoidSdf(const Vector3d& p, const Vector3d& c, const Vector3d& r, const Eigen::Matrix3d& R) {
  const Vector3d q = R.transpose() * (p - c);
  const double k0 = q.cwiseQuotient(r).norm();
  const double k1 = q.cwiseQuotient(r.cwiseProduct(r)).norm();
  return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -r.minCoeff();
}

// A capsule from a to b with radius r.
double CapsuleSdf(const Vector3d& p, const Vector3d& a, const Vector3d& b, double r) {
  const Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm() - r;
}

// Polynomial smooth minimum (blend radius k).
double SmoothMin(double a, double b, double k) {
  const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b * (1 - h) + a * h - k * h * (1 - h);
}

// ---- Convex pieces ----

Mesh Hull(const std::vector<Vector3d>& points) { return ConvexHull(points); }

// A ring segment of a hollow cylinder (radii r0 < r1, z in [z0, z1], angles [t0, t1]).
Mesh RingSegment(double r0, double r1, double z0, double z1, double t0, double t1) {
  std::vector<Vector3d> points;
  for (int k = 0; k <= 2; ++k) {
    const double t = t0 + (t1 - t0) * k / 2.0;
    for (double r : {r0, r1})
      for (double z : {z0, z1}) points.emplace_back(r * std::cos(t), r * std::sin(t), z);
  }
  return Hull(points);
}

// A regular prism approximating a cylinder about z (vertices on the circle).
Mesh CylinderPiece(double radius, double z0, double z1, int segments = 32) {
  std::vector<Vector3d> points;
  for (int s = 0; s < segments; ++s) {
    const double t = 2 * M_PI * s / segments;
    for (double z : {z0, z1}) points.emplace_back(radius * std::cos(t), radius * std::sin(t), z);
  }
  return Hull(points);
}

// Segments of a torus tube in the x–z plane between angles [t0, t1] (angle measured in x–z from +x).
std::vector<Mesh> TorusPieces(const Vector3d& c, double a, double b, double t0, double t1, int count) {
  std::vector<Mesh> pieces;
  for (int k = 0; k < count; ++k) {
    std::vector<Vector3d> points;
    for (double t : {t0 + (t1 - t0) * k / count, t0 + (t1 - t0) * (k + 1) / count}) {
      const Vector3d centre = c + a * Vector3d(std::cos(t), 0, std::sin(t));
      const Vector3d radial(std::cos(t), 0, std::sin(t));
      for (int s = 0; s < 12; ++s) {
        const double u = 2 * M_PI * s / 12;
        points.push_back(centre + b * (std::cos(u) * radial + std::sin(u) * Vector3d::UnitY()));
      }
    }
    pieces.push_back(Hull(points));
  }
  return pieces;
}

Mesh BoxPiece(const Vector3d& lo, const Vector3d& hi) {
  std::vector<Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return Hull(points);
}

// Convex pieces that cover a meshed solid: the grid is cut into blocks of `block` cells; each
// block's piece is the hull of the inside grid nodes and surface vertices within the block grown
// by one cell. Every surface triangle lies in some grown block, so the pieces cover the solid
// the mesh bounds (they over-cover concavities by at most a block).
std::vector<Mesh> BlockPieces(const Sdf& sdf, const Mesh& surface, const Eigen::AlignedBox3d& box, double cell, int block) {
  const double size = block * cell;
  const Eigen::Vector3i blocks = (box.sizes() / size).array().ceil().cast<int>();
  std::vector<std::vector<Vector3d>> points(static_cast<size_t>(blocks.prod()));
  auto add = [&](const Vector3d& p) {
    // Into every block whose grown box contains p.
    const Eigen::Vector3i lo = ((p - box.min() - Vector3d::Constant(cell)) / size).array().floor().cast<int>();
    const Eigen::Vector3i hi = ((p - box.min() + Vector3d::Constant(cell)) / size).array().floor().cast<int>();
    for (int z = std::max(0, lo.z()); z <= std::min(blocks.z() - 1, hi.z()); ++z)
      for (int y = std::max(0, lo.y()); y <= std::min(blocks.y() - 1, hi.y()); ++y)
        for (int x = std::max(0, lo.x()); x <= std::min(blocks.x() - 1, hi.x()); ++x)
          points[(static_cast<size_t>(z) * blocks.y() + y) * blocks.x() + x].push_back(p);
  };
  const Eigen::Vector3i nodes = (box.sizes() / cell).array().ceil().cast<int>() + 1;
  for (int k = 0; k < nodes.z(); ++k)
    for (int j = 0; j < nodes.y(); ++j)
      for (int i = 0; i < nodes.x(); ++i) {
        const Vector3d p = box.min() + cell * Vector3d(i, j, k);
        if (sdf(p) < 0) add(p);
      }
  for (const Vector3d& v : surface.vertices) add(v);
  std::vector<Mesh> pieces;
  for (const std::vector<Vector3d>& cloud : points) {
    if (cloud.size() < 4) continue;
    Mesh hull = Hull(cloud);
    if (!hull.empty() && hull.SignedVolume() > 1e-9) pieces.push_back(std::move(hull));
  }
  return pieces;
}

PosedPrimitive Posed(const Primitive& shape, const Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  PosedPrimitive posed{shape, Eigen::Isometry3d::Identity()};
  posed.X_BP.linear() = R;
  posed.X_BP.translation() = p;
  return posed;
}

// ---- Exact polyhedra ----

// Ear-clipping triangulation of a simple counter-clockwise polygon.
std::vector<Eigen::Vector3i> Triangulate(const std::vector<Vector2d>& polygon) {
  std::vector<int> remaining(polygon.size());
  for (size_t i = 0; i < polygon.size(); ++i) remaining[i] = static_cast<int>(i);
  std::vector<Eigen::Vector3i> triangles;
  auto cross = [](const Vector2d& a, const Vector2d& b, const Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  while (remaining.size() > 3) {
    bool clipped = false;
    for (size_t i = 0; i < remaining.size() && !clipped; ++i) {
      const int a = remaining[(i + remaining.size() - 1) % remaining.size()], b = remaining[i],
                c = remaining[(i + 1) % remaining.size()];
      if (cross(polygon[a], polygon[b], polygon[c]) <= 1e-15) continue;  // reflex or collinear
      bool empty = true;
      for (int j : remaining) {
        if (j == a || j == b || j == c) continue;
        const Vector2d& q = polygon[j];
        if (cross(polygon[a], polygon[b], q) >= 0 && cross(polygon[b], polygon[c], q) >= 0 &&
            cross(polygon[c], polygon[a], q) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      triangles.emplace_back(a, b, c);
      remaining.erase(remaining.begin() + static_cast<long>(i));
      clipped = true;
    }
    if (!clipped) break;  // not simple; cannot happen for the library's polygons
  }
  if (remaining.size() == 3) triangles.emplace_back(remaining[0], remaining[1], remaining[2]);
  return triangles;
}

// A prism: the counter-clockwise polygon in the (x, z) plane extruded along y over [y0, y1].
Mesh ExtrudeXz(const std::vector<Vector2d>& polygon, double y0, double y1) {
  Mesh mesh;
  const int n = static_cast<int>(polygon.size());
  for (double y : {y0, y1})
    for (const Vector2d& q : polygon) mesh.vertices.emplace_back(q.x(), y, q.y());
  // Counter-clockwise in (x, z) faces -y (x × z = -y): the y0 cap keeps the order, y1 reverses.
  for (const Eigen::Vector3i& t : Triangulate(polygon)) {
    mesh.triangles.emplace_back(t[0], t[1], t[2]);
    mesh.triangles.emplace_back(t[0] + n, t[2] + n, t[1] + n);
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(i, i + n, j + n);
    mesh.triangles.emplace_back(i, j + n, j);
  }
  return mesh;
}

// The committed files hold micrometres; round the surface the same way here so that the mesh in
// memory is the mesh in the file, and drop what rounding made degenerate.
Mesh FinishSurface(Mesh mesh) {
  for (Vector3d& v : mesh.vertices) {
    for (int a = 0; a < 3; ++a) v[a] = std::round(v[a] * 1e6) / 1e6;
  }
  CleanMesh(&mesh, 1e-12);
  return mesh;
}

// ---- The objects ----

ObjectDesign TShape() {
  // Cross-bar 0.30 × 0.05 × 0.05 on a stem 0.05 × 0.05 × 0.25; 0.30 tall, centred on its box.
  ObjectDesign o{"t_shape", "A", "T shape: cross-bar 0.30 x 0.05 x 0.05 m on a stem 0.05 x 0.05 x 0.25 m", {}, {}, {}};
  const std::vector<Vector2d> outline{{-0.15, 0.10}, {-0.025, 0.10}, {-0.025, -0.15}, {0.025, -0.15},
                                      {0.025, 0.10},  {0.15, 0.10},   {0.15, 0.15},    {-0.15, 0.15}};
  o.surface = ExtrudeXz(outline, -0.025, 0.025);
  o.convex_pieces = {BoxPiece({-0.15, -0.025, 0.10}, {0.15, 0.025, 0.15}),
                     BoxPiece({-0.025, -0.025, -0.15}, {0.025, 0.025, 0.10})};
  o.primitives = {Posed(Primitive::Box({0.30, 0.05, 0.05}), {0, 0, 0.125}),
                  Posed(Primitive::Box({0.05, 0.05, 0.25}), {0, 0, -0.025})};
  return o;
}

struct CupSpec {
  std::string name, label, description;
  double radius, height, wall, bottom;    // body
  double handle_major, handle_minor;      // torus loop in the x–z plane on the +x side
  double handle_reach;                    // outermost x of the handle from the body axis
  double handle_z;                        // height of the loop's centre (object frame)
  double cell;                            // meshing grid
};

// A cup-like vessel: a wall with thickness, a bottom, an open top, and a handle with a hole.
ObjectDesign Vessel(const CupSpec& s) {
  ObjectDesign o{s.name, s.label, s.description, {}, {}, {}};
  const double h = 0.5 * s.height;
  const double r_in = s.radius - s.wall;
  const Vector3d torus_centre(s.handle_reach - s.handle_major - s.handle_minor, 0, s.handle_z);
  const double clip_x = s.radius - 0.5 * s.wall;  // the handle ends in the middle of the wall
  const Sdf sdf = [=](const Vector3d& p) {
    const double outer = CylinderSdf(p, s.radius, -h, h);
    const double cavity = CylinderSdf(p, r_in, -h + s.bottom, h + 1.0);
    const double body = std::max(outer, -cavity);
    const double handle = std::max(TorusXzSdf(p, torus_centre, s.handle_major, s.handle_minor), clip_x - p.x());
    return std::min(body, handle);
  };
  Eigen::AlignedBox3d box(Vector3d(-s.radius, -s.radius, -h), Vector3d(s.handle_reach, s.radius, h));
  o.surface = FinishSurface(MeshSdf(sdf, box, s.cell));

  // Convex pieces: wall segments, the bottom disc, and handle segments outside the wall.
  const int segments = 24;
  for (int k = 0; k < segments; ++k) {
    o.convex_pieces.push_back(RingSegment(r_in, s.radius, -h, h, 2 * M_PI * k / segments, 2 * M_PI * (k + 1) / segments));
  }
  o.convex_pieces.push_back(CylinderPiece(s.radius, -h, -h + s.bottom));
  // Handle angles (in x–z about the torus centre) whose tube centre lies beyond the clip plane.
  const double reach = std::acos(std::clamp((clip_x - torus_centre.x()) / s.handle_major, -1.0, 1.0));
  for (Mesh& piece : TorusPieces(torus_centre, s.handle_major, s.handle_minor, -reach, reach, 16)) {
    o.convex_pieces.push_back(std::move(piece));
  }

  // Primitive decomposition: the body as a cylinder, the handle as a box around its loop.
  o.primitives.push_back(Posed(Primitive::Cylinder(s.radius, s.height), {0, 0, 0}));
  const double hx = s.handle_reach - s.radius;
  const double loop_height = 2 * (s.handle_major * std::sin(std::min(reach, M_PI / 2)) + s.handle_minor);
  o.primitives.push_back(Posed(Primitive::Box({hx, 2 * s.handle_minor, loop_height}),
                               {s.radius + 0.5 * hx, 0, s.handle_z}));
  return o;
}

ObjectDesign DogStatue() {
  // A sitting dog: smooth union of ellipsoids and capsules with a rippled, erratic surface;
  // deeply concave between the legs, under the head and around the ears.
  ObjectDesign o{"dog_statue", "D", "dog statue: sitting dog, concave with an erratic surface, about 0.14 x 0.26 x 0.23 m",
                 {}, {}, {}};
  struct Ellipsoid { Vector3d c, r; Eigen::Matrix3d R; };
  struct Capsule { Vector3d a, b; double r; };
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(-0.35, Vector3d::UnitX()).toRotationMatrix();
  const std::vector<Ellipsoid> ellipsoids{
      {{0, -0.055, -0.060}, {0.068, 0.068, 0.052}, I},        // haunches
      {{0, 0.005, -0.005}, {0.048, 0.055, 0.072}, tilt},      // chest
      {{0, 0.045, 0.068}, {0.040, 0.048, 0.038}, I},          // head
      {{0, 0.098, 0.058}, {0.021, 0.030, 0.019}, I},          // snout
      {{0.028, 0.030, 0.100}, {0.011, 0.014, 0.024}, I},      // ears
      {{-0.028, 0.030, 0.100}, {0.011, 0.014, 0.024}, I},
      {{0.047, 0.018, -0.100}, {0.021, 0.034, 0.012}, I},     // rear paws
      {{-0.047, 0.018, -0.100}, {0.021, 0.034, 0.012}, I},
  };
  const std::vector<Capsule> capsules{
      {{0.024, 0.050, -0.100}, {0.024, 0.030, -0.015}, 0.015},   // front legs
      {{-0.024, 0.050, -0.100}, {-0.024, 0.030, -0.015}, 0.015},
      {{0, -0.112, -0.090}, {0, -0.122, -0.035}, 0.009},        // tail
  };
  auto base = [=](const Vector3d& p) {
    double d = 1.0;
    for (const Ellipsoid& e : ellipsoids) d = SmoothMin(d, EllipsoidSdf(p, e.c, e.r, e.R), 0.012);
    for (const Capsule& c : capsules) d = SmoothMin(d, CapsuleSdf(p, c.a, c.b, c.r), 0.008);
    return d;
  };
  // Ripples of about 1.5 mm on wavelengths of 1–3 cm make the surface erratic.
  auto ripple = [](const Vector3d& p) {
    return 0.0008 * std::sin(310 * p.x() + 1.3) * std::sin(270 * p.y() + 0.4) +
           0.0007 * std::sin(230 * p.z() + 170 * p.x() + 2.1) + 0.0005 * std::sin(420 * p.y() - 260 * p.z());
  };
  const Sdf sdf = [=](const Vector3d& p) { return base(p) + ripple(p); };
  Eigen::AlignedBox3d box(Vector3d(-0.08, -0.15, -0.13), Vector3d(0.08, 0.14, 0.14));
  o.surface = FinishSurface(MeshSdf(sdf, box, 0.0025));

  // The rippled, blended surface leaves the parts' own hulls, so the pieces come from the mesh.
  o.convex_pieces = BlockPieces(sdf, o.surface, box, 0.0025, 12);

  // Primitive decomposition: spheres for the round parts, cylinders for legs and tail, a box snout.
  o.primitives = {
      Posed(Primitive::Sphere(0.064), {0, -0.055, -0.060}),
      Posed(Primitive::Cylinder(0.050, 0.13), {0, 0.005, -0.005}, tilt),
      Posed(Primitive::Sphere(0.042), {0, 0.045, 0.068}),
      Posed(Primitive::Box({0.042, 0.060, 0.038}), {0, 0.098, 0.058}),
      Posed(Primitive::Cylinder(0.015, 0.09), {0.024, 0.040, -0.058}),
      Posed(Primitive::Cylinder(0.015, 0.09), {-0.024, 0.040, -0.058}),
      Posed(Primitive::Cone(0.012, 0.05), {0.028, 0.030, 0.100}),
      Posed(Primitive::Cone(0.012, 0.05), {-0.028, 0.030, 0.100}),
  };
  return o;
}

ObjectDesign Box(const std::string& name, const Vector3d& size) {
  ObjectDesign o{name, "", "big box " + FormatDouble(size.x()) + " x " + FormatDouble(size.y()) + " x " +
                              FormatDouble(size.z()) + " m", {}, {}, {}};
  o.surface = Tessellate(Primitive::Box(size));
  o.convex_pieces = {BoxPiece(-0.5 * size, 0.5 * size)};
  o.primitives = {Posed(Primitive::Box(size), {0, 0, 0})};
  return o;
}

ObjectDesign Ketchup() {
  // A squeeze bottle: body Ø 0.057 with rounded shoulders, cap Ø 0.043; 0.155 tall.
  ObjectDesign o{"ketchup", "", "ketchup bottle: body 0.057 m diameter, cap 0.043 m, 0.155 m tall", {}, {}, {}};
  const double h = 0.0775;
  const double body_top = -h + 0.118, rounding = 0.010;
  const Sdf sdf = [=](const Vector3d& p) {
    const double body = CylinderSdf(p, 0.0285 - rounding, -h + rounding, body_top - rounding) - rounding;
    const double cap = CylinderSdf(p, 0.0215, body_top - 0.01, h);
    return SmoothMin(body, cap, 0.006);
  };
  const Eigen::AlignedBox3d box(Vector3d(-0.03, -0.03, -h), Vector3d(0.03, 0.03, h));
  o.surface = FinishSurface(MeshSdf(sdf, box, 0.002));
  // The blend at the shoulder leaves the two cylinders, so the pieces come from the mesh.
  o.convex_pieces = BlockPieces(sdf, o.surface, box, 0.002, 20);
  o.primitives = {Posed(Primitive::Cylinder(0.0285, body_top + h), {0, 0, 0.5 * (body_top - h)}),
                  Posed(Primitive::Cylinder(0.0215, h - body_top), {0, 0, 0.5 * (body_top + h)})};
  return o;
}

}  // namespace

std::vector<ObjectDesign> BuildObjectLibrary() {
  std::vector<ObjectDesign> library;
  library.push_back(TShape());
  library.push_back(Vessel({"mug_small", "B", "small mug: 0.106 m diameter, 0.109 m tall, 0.137 m with its handle",
                            0.053, 0.109, 0.005, 0.008, 0.028, 0.0065, 0.137 - 0.053, 0.002, 0.002}));
  library.push_back(Vessel({"mug_large", "C", "large mug: 0.102 m diameter, 0.136 m tall, 0.156 m with its handle",
                            0.051, 0.136, 0.005, 0.008, 0.038, 0.0070, 0.156 - 0.051, 0.004, 0.002}));
  library.push_back(DogStatue());
  library.push_back(Box("box_big_1", {0.20, 0.10, 0.20}));
  library.push_back(Box("box_big_2", {0.30, 0.10, 0.10}));
  library.push_back(Vessel({"pitcher", "", "pitcher: body 0.118 m diameter, 0.151 m tall, 0.175 m with its handle",
                            0.059, 0.151, 0.005, 0.006, 0.045, 0.008, 0.175 - 0.059, 0.008, 0.002}));
  library.push_back(Ketchup());
  return library;
}

namespace {

std::string Vec(const Vector3d& v) {
  // Appended piece by piece: "[" + std::string trips GCC 12's false -Wrestrict.
  std::string s = "[";
  s += FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) + "]";
  return s;
}

std::string PrimitivesYaml(const ObjectDesign& o) {
  std::ostringstream out;
  out << "# Primitive decomposition of " << o.name << " for the shape-primitives baseline.\n"
      << "# Written by graspsynth_make_objects; do not edit.\n"
      << "primitives:\n";
  for (const PosedPrimitive& p : o.primitives) {
    const Eigen::Quaterniond q = CanonicalQuat(p.X_BP);
    out << "  - {type: " << p.shape.TypeName();
    if (p.shape.type == PrimitiveType::kBox) {
      out << ", size: " << Vec(p.shape.size);
    } else {
      out << ", radius: " << FormatDouble(p.shape.radius);
      if (p.shape.type != PrimitiveType::kSphere) out << ", length: " << FormatDouble(p.shape.length);
    }
    out << ", pose: {position: " << Vec(p.X_BP.translation()) << ", orientation: [" << FormatDouble(q.w()) << ", "
        << FormatDouble(q.x()) << ", " << FormatDouble(q.y()) << ", " << FormatDouble(q.z()) << "]}}\n";
  }
  return out.str();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ObjectLibraryFiles(const std::vector<ObjectDesign>& library) {
  std::vector<std::pair<std::string, std::string>> files;
  const std::string stamp = "Written by graspsynth_make_objects; do not edit.";
  for (const ObjectDesign& o : library) {
    files.emplace_back(o.name + ".obj", ObjText({{o.name, o.surface}}, o.description + "\n" + stamp));
    std::vector<std::pair<std::string, Mesh>> pieces;
    for (size_t i = 0; i < o.convex_pieces.size(); ++i) pieces.emplace_back("piece_" + std::to_string(i), o.convex_pieces[i]);
    files.emplace_back(o.name + "_pieces.obj", ObjText(pieces, "Convex collision pieces of " + o.name + "\n" + stamp));
    files.emplace_back(o.name + "_primitives.yaml", PrimitivesYaml(o));
  }
  return files;
}

}  // namespace graspsynth
