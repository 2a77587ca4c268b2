// Shapes: triangle meshes (obj, ply, serialized, rectangle, cube) and analytic shapes
// (sphere, disk). A shape owns its BSDF and, when it glows, its area emitter.
#pragma once
#include "core/geometry/interaction.h"
#include "core/math/distribution.h"
#include "core/math/transform.h"
#include "core/object.h"
#include "core/properties.h"
#include <memory>
#include <vector>

namespace lp {

class BSDF;
class Emitter;

struct TriangleMesh {
  std::vector<Point3> positions;
  std::vector<Normal3> normals;  // per vertex, or empty
  std::vector<Point2> uvs;       // per vertex, or empty
  std::vector<uint32_t> indices; // three per triangle
  size_t triangleCount() const { return indices.size() / 3; }
};

// A sampled surface point. It names its place on the shape the way a ray hit there would (the
// primitive and intersect()'s or Embree's parameters), so that Shape::interactionAt() gives it
// exactly the uv, normals and frame that hit gets: a textured emitter then reads the same texel
// whether its point was sampled or hit.
struct PositionSample {
  Point3 p{0.f};
  Normal3 n{0, 0, 1};  // the geometric normal a hit at p reports (si.ng)
  uint32_t prim = 0;   // triangle index (meshes), 0 for analytic shapes
  Point2 b{0.f};       // Embree's barycentrics (meshes) or the analytic shape's intersect() uv
  float pdf = 0.f;     // per unit area
};

class Shape : public Object {
 public:
  enum class Geometry { Triangles, Analytic };

  ObjectKind kind() const override { return ObjectKind::Shape; }
  virtual Geometry geometry() const = 0;
  // Triangles in world space (Geometry::Triangles only).
  virtual const TriangleMesh* mesh() const { return nullptr; }
  // A shape with nothing to render (a mesh file whose triangles all have zero area): the scene
  // leaves it out, with its emitter. Its loader has said so.
  virtual bool empty() const { return false; }
  // Analytic shapes: nearest hit with ray.tMin < t < ray.tMax; fills t and the surface uv.
  virtual bool intersect(const Ray& ray, float& t, Point2& uv) const { return false; }
  // World-space bounds (analytic shapes).
  virtual void bounds(Point3& lo, Point3& hi) const = 0;

  // Completes a hit: position, normals, shading frame, uv, tangents. `b` are Embree's
  // barycentrics for triangles, or the analytic uv.
  virtual void fillInteraction(const Ray& ray, float t, uint32_t prim, const Point2& b, SurfaceInteraction& si) const = 0;

  virtual float area() const = 0;
  // A point uniformly distributed by area.
  virtual void samplePosition(const Point2& u, PositionSample& ps) const = 0;
  float pdfPosition() const { return 1.f / area(); }
  // A point seen from `ref`, with its density per solid angle at ref. The default samples by
  // area and converts; spheres sample the visible cone instead.
  virtual bool sampleDirect(const Point3& ref, const Point2& u, PositionSample& ps, float& pdfSolidAngle) const;
  virtual float pdfDirect(const Point3& ref, const Point3& p, const Normal3& n) const;
  // The interaction a ray hitting the sampled point gets (uv, normals, shading frame, tangents):
  // fillInteraction() at the sample's parameters, as if the ray arrived along -ps.n.
  void interactionAt(const PositionSample& ps, SurfaceInteraction& si) const;

  const BSDF* bsdf() const { return bsdf_.get(); }
  const Emitter* emitter() const { return emitter_.get(); }
  std::shared_ptr<const BSDF> bsdfPtr() const { return bsdf_; }
  std::shared_ptr<Emitter> emitterPtr() const { return emitter_; }
  void setBSDF(std::shared_ptr<const BSDF> b) { bsdf_ = std::move(b); }
  // Makes `e` this shape's area emitter (it must be an area emitter).
  void setEmitter(std::shared_ptr<Emitter> e);
  const std::string& name() const { return name_; }

 protected:
  // Reads the parameters every shape shares: bsdf and emitter children, `id`.
  void readCommon(const Properties& props);
  std::shared_ptr<const BSDF> bsdf_;
  std::shared_ptr<Emitter> emitter_;
  std::string name_;
};

// A triangle mesh shape; obj/ply/serialized loaders and rectangle/cube produce one.
class MeshShape : public Shape {
 public:
  // Takes an object-space mesh, applies toWorld, and builds the area distribution. Mitsuba's
  // conventions: faceNormals drops vertex normals, flipNormals flips both normal kinds.
  MeshShape(const Properties& props, TriangleMesh objectSpace, const std::string& typeName);
  Geometry geometry() const override { return Geometry::Triangles; }
  const TriangleMesh* mesh() const override { return &mesh_; }
  void bounds(Point3& lo, Point3& hi) const override;
  void fillInteraction(const Ray& ray, float t, uint32_t prim, const Point2& b, SurfaceInteraction& si) const override;
  float area() const override { return area_; }
  bool empty() const override { return mesh_.triangleCount() == 0; }
  void samplePosition(const Point2& u, PositionSample& ps) const override;
  std::string toString() const override;

 private:
  // What a hit needs of its triangle that does not depend on where in it the hit lies, computed
  // once at load instead of at every hit (fillInteraction was the costliest function of the
  // path tracer's profile; docs/performance.md). 36 bytes a triangle.
  struct TriangleFrame {
    Normal3 ng{0.f};          // unit geometric normal of the winding, before flipNormals
    Vec3 dpdu{0.f}, dpdv{0.f};  // tangents from the uv parameterisation (or a basis around ng)
  };
  TriangleFrame frameOf(size_t triangle) const;

  TriangleMesh mesh_;
  std::vector<TriangleFrame> frames_;
  std::string typeName_;
  bool flipNormals_ = false;
  float area_ = 0.f;
  DiscreteDistribution triangleAreas_;
};

}  // namespace lp
