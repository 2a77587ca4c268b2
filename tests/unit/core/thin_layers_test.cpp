// Ray offsets against thin layered geometry: three parallel squares 1e-4 apart (like the
// double-layer roller blinds of the living-room scene), near the origin and 1e4 away from it
// along their plane. A ray spawned from a hit on one layer towards the next must hit that next
// layer (not its own layer, not the one beyond), and a shadow ray between points on two layers is
// occluded exactly when the third lies between them.
//
// (1e4 away along the normal the layers cannot exist in float: the spacing of floats there is
// 1e-3. The offset along the plane checks that the large coordinates do not leak into the offset
// along the normal, whose coordinate stays small.)
//
// Broken variants rejected (in offsetRayOrigin): a fixed epsilon of 1e-4 along the normal fails
// both scales: of 1000 rays down to the middle layer and back up, 153 (near the origin) and 137
// (at 1e4) hit a wrong layer, and 994 and 986 of 1000 point triples got a wrong visibility; a
// fixed 1e-5 passes here but self-intersects in RayOffset.NoSelfIntersectionAtLargeScales
// (1044 of 2000 rays at scales 1e3 and 1e5), so no fixed epsilon passes both; an epsilon of
// 1e-4 x |position| (Mitsuba 0.6's, the living-room leak) fails here everywhere: 274 and 1000
// of 1000 rays, 1000 and 1000 triples.
#include "core/accel/accel.h"
#include "core/accel/ray_offset.h"
#include "core/math/rng.h"
#include "core/plugin/plugin.h"
#include "core/shape/shape.h"
#include <gtest/gtest.h>
#include <cstdio>

namespace {

using lp::Point3;
using lp::Vec3;

constexpr float kGap = 1e-4f;

struct Layers {
  std::vector<std::shared_ptr<lp::Shape>> shapes;  // top (index 0), middle, bottom
  std::unique_ptr<lp::Accel> accel;
  Vec3 n;  // the layers' normal (up, from bottom to top)
};

// Squares of half-size 1 with normal `up`, the top one at `centre`, each next one kGap below.
Layers makeLayers(const Point3& centre, const lp::Transform& tilt) {
  Layers l;
  l.n = glm::normalize(tilt.vector(Vec3(0, 0, 1)));
  for (int i = 0; i < 3; ++i) {
    lp::Properties p("rectangle");
    p.setTransform("toWorld", lp::Transform::translate(Vec3(centre) - float(i) * kGap * l.n) * tilt);
    l.shapes.push_back(
        std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, "rectangle", p)));
  }
  l.accel = std::make_unique<lp::Accel>(l.shapes);
  return l;
}

// The hit of `ray`, completed as a render completes it; its layer in `layer` (-1: no hit).
lp::SurfaceInteraction hitOf(const Layers& l, const lp::Ray& ray, int& layer) {
  lp::RayHit h;
  lp::SurfaceInteraction si;
  layer = l.accel->intersect(ray, h) ? int(h.shapeIndex) : -1;
  if (layer >= 0) l.shapes[size_t(layer)]->fillInteraction(ray, h.t, h.primIndex, h.b, si);
  return si;
}

struct Scale {
  const char* name;
  Point3 centre;
};

// The far centre is 1e4 away along x, which the tilt keeps in the layers' plane.
const Scale kScales[] = {{"near the origin", Point3(0.1f, -0.2f, 0.75f)}, {"1e4 from the origin", Point3(1e4f, -0.2f, 0.75f)}};

// Tilted about x, so the normal is not an axis and the offset is not along one coordinate only.
lp::Transform tilt() { return lp::Transform::rotate(Vec3(1, 0, 0), 25.f); }

// A point on the top layer hit from above, within 0.8 of its centre (so that the spawned rays,
// which travel at most 1e-2 sideways, stay over the other layers).
lp::SurfaceInteraction topHit(const Layers& l, const Scale& s, lp::PCG32& rng) {
  Vec3 t, b;
  lp::coordinateSystem(l.n, t, b);
  const Point3 target = s.centre + (1.6f * rng.nextFloat() - 0.8f) * t + (1.6f * rng.nextFloat() - 0.8f) * b;
  const Point3 eye = target + 2.f * glm::normalize(l.n + 0.3f * t);
  int layer;
  const lp::SurfaceInteraction si = hitOf(l, lp::Ray{eye, glm::normalize(target - eye), 0.f, lp::Infinity}, layer);
  EXPECT_EQ(layer, 0) << "the camera ray must hit the top layer";
  return si;
}

// A direction towards the lower layers, from nearly grazing (cos 0.01) to along -n.
Vec3 randomDown(const Layers& l, lp::PCG32& rng) {
  Vec3 t, b;
  lp::coordinateSystem(l.n, t, b);
  const float c = 0.01f + 0.99f * rng.nextFloat(), phi = 2.f * lp::Pi * rng.nextFloat();
  return glm::normalize(-c * l.n + std::sqrt(1.f - c * c) * (std::cos(phi) * t + std::sin(phi) * b));
}

TEST(ThinLayers, RaysSpawnedTowardsTheNextLayerHitIt) {
  for (const Scale& s : kScales) {
    const Layers l = makeLayers(s.centre, tilt());
    lp::PCG32 rng(12, 5);
    int wrong = 0;
    for (int i = 0; i < 1000; ++i) {
      lp::SurfaceInteraction si = topHit(l, s, rng);
      // Downwards to the middle layer, then back up from there.
      const Vec3 down = randomDown(l, rng);
      for (int expected : {1, 0}) {
        const Vec3 d = expected == 1 ? down : -down;
        int layer;
        const lp::SurfaceInteraction next = hitOf(l, lp::spawnRay(si, d), layer);
        if (layer != expected) {
          if (++wrong <= 3)
            ADD_FAILURE() << s.name << ": a ray spawned from layer " << (expected == 1 ? 0 : 1) << " with cos "
                          << std::abs(glm::dot(down, l.n)) << " hit layer " << layer << " instead of " << expected;
          break;
        }
        si = next;  // the middle layer's hit, to go back up from
      }
    }
    std::printf("  %s: %d of 1000 rays down to the middle layer and back up hit a wrong layer\n", s.name, wrong);
    EXPECT_EQ(wrong, 0) << s.name;
  }
}

TEST(ThinLayers, ShadowRaysBetweenLayersSeeExactlyTheLayerBetween) {
  for (const Scale& s : kScales) {
    const Layers l = makeLayers(s.centre, tilt());
    lp::PCG32 rng(4, 9);
    int wrong = 0;
    for (int i = 0; i < 1000; ++i) {
      const lp::SurfaceInteraction top = topHit(l, s, rng);
      // Points on the middle and bottom layers below it, hit by rays spawned downwards.
      const lp::Vec3 down = randomDown(l, rng);
      int layer;
      const lp::SurfaceInteraction middle = hitOf(l, lp::spawnRay(top, down), layer);
      if (layer != 1) {
        ++wrong;
        continue;
      }
      const lp::SurfaceInteraction bottom = hitOf(l, lp::spawnRay(middle, randomDown(l, rng)), layer);
      if (layer != 2) {
        ++wrong;
        continue;
      }
      // Neighbouring layers see each other; top and bottom are separated by the middle one.
      const bool topMiddle = l.accel->occluded(lp::spawnRayTo(top, middle.p, middle.ng));
      const bool middleBottom = l.accel->occluded(lp::spawnRayTo(middle, bottom.p, bottom.ng));
      const bool topBottom = l.accel->occluded(lp::spawnRayTo(top, bottom.p, bottom.ng));
      const bool bottomTop = l.accel->occluded(lp::spawnRayTo(bottom, top.p, top.ng));
      if (topMiddle || middleBottom || !topBottom || !bottomTop) {
        if (++wrong <= 3)
          ADD_FAILURE() << s.name << ": occluded top-middle " << topMiddle << ", middle-bottom " << middleBottom
                        << ", top-bottom " << topBottom << ", bottom-top " << bottomTop;
      }
    }
    std::printf("  %s: %d of 1000 point triples with a wrong visibility\n", s.name, wrong);
    EXPECT_EQ(wrong, 0) << s.name;
  }
}

}  // namespace
