// core/properties.h: typed getters and defaults, the conversions they allow, wrong-type and
// missing-key errors with locations, and the tracking of keys a plugin never read.
#include "core/properties.h"
#include <gtest/gtest.h>

using namespace lp;

namespace {
SourceLocation at(int line, int column) { return SourceLocation{"s.xml", line, column}; }

struct FakeObject : Object {
  explicit FakeObject(ObjectKind k) : k_(k) {}
  ObjectKind kind() const override { return k_; }
  std::string toString() const override { return "fake"; }
  ObjectKind k_;
};
struct FakeTexture : FakeObject {
  FakeTexture() : FakeObject(ObjectKind::Texture) {}
};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const LoadError& e) {
    return e.describe();
  }
  return "(no LoadError)";
}

Properties sample() {
  Properties p("diffuse");
  p.setLocation(at(1, 1));
  p.setBool("b", true, at(2, 3));
  p.setInt("i", -12, at(3, 3));
  p.setFloat("f", 0.25, at(4, 3));
  p.setString("s", "hello", at(5, 3));
  p.setColor("c", Spectrum(0.1f, 0.2f, 0.3f), at(6, 3));
  p.setPoint("p", Point3(1, 2, 3), at(7, 3));
  p.setVector("v", Vec3(0, 0, -1), at(8, 3));
  p.setTransform("t", Transform::translate(Vec3(4, 5, 6)), at(9, 3));
  return p;
}
}  // namespace

TEST(Properties, TypedGettersReturnWhatWasSet) {
  const Properties p = sample();
  EXPECT_EQ(p.pluginType(), "diffuse");
  EXPECT_TRUE(p.getBool("b"));
  EXPECT_EQ(p.getInt("i"), -12);
  EXPECT_FLOAT_EQ(p.getFloat("f"), 0.25f);
  EXPECT_EQ(p.getString("s"), "hello");
  EXPECT_EQ(p.getColor("c"), Spectrum(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(p.getPoint("p"), Point3(1, 2, 3));
  EXPECT_EQ(p.getVector("v"), Vec3(0, 0, -1));
  EXPECT_EQ(p.getTransform("t").point(Point3(0)), Point3(4, 5, 6));
  EXPECT_EQ(p.type("c"), PropertyType::Color);
  EXPECT_EQ(p.type("t"), PropertyType::Transform);
  EXPECT_EQ(p.location("f").str(), "s.xml:4:3");
  EXPECT_EQ(p.location("absent").str(), "s.xml:1:1");
}

TEST(Properties, DefaultsApplyOnlyToAbsentKeys) {
  const Properties p = sample();
  EXPECT_FALSE(p.getBool("nb", false));
  EXPECT_TRUE(p.getBool("b", false));
  EXPECT_EQ(p.getInt("ni", 7), 7);
  EXPECT_EQ(p.getInt("i", 7), -12);
  EXPECT_FLOAT_EQ(p.getFloat("nf", 2.5f), 2.5f);
  EXPECT_EQ(p.getString("ns", "x"), "x");
  EXPECT_EQ(p.getColor("nc", Spectrum(0.5f)), Spectrum(0.5f));
  EXPECT_EQ(p.getPoint("np", Point3(9)), Point3(9));
  EXPECT_EQ(p.getVector("nv", Vec3(0, 1, 0)), Vec3(0, 1, 0));
  EXPECT_TRUE(p.getTransform("nt", Transform()).isIdentity());
  EXPECT_EQ(p.getObject("no"), nullptr);
}

TEST(Properties, AllowedConversions) {
  Properties p("x");
  p.setInt("n", 3);
  p.setFloat("g", 0.5);
  p.setPoint("dir", Point3(0, 1, 0));
  EXPECT_FLOAT_EQ(p.getFloat("n"), 3.f);             // integer where a float is expected
  EXPECT_EQ(p.getColor("g"), Spectrum(0.5f));        // float becomes grey
  EXPECT_EQ(p.getColor("n"), Spectrum(3.f));         // so does an integer
  EXPECT_EQ(p.getVector("dir"), Vec3(0, 1, 0));      // <point> accepted for a direction
}

TEST(Properties, WrongTypeIsAnErrorAtTheValue) {
  const Properties p = sample();
  const std::string e = errorOf([&] { p.getInt("f"); });
  EXPECT_EQ(e.rfind("s.xml:4:3: error: ", 0), 0u) << e;
  EXPECT_NE(e.find("parameter \"f\" of \"diffuse\" must be a"), std::string::npos) << e;
  EXPECT_NE(e.find("integer, not a float"), std::string::npos) << e;
  EXPECT_NE(errorOf([&] { p.getFloat("s"); }).find("must be a float, not a string"), std::string::npos);
  EXPECT_NE(errorOf([&] { p.getBool("i", false); }).find("s.xml:3:3: error:"), std::string::npos);
  EXPECT_NE(errorOf([&] { p.getPoint("v"); }).find("must be a point, not a vector"), std::string::npos);
  EXPECT_NE(errorOf([&] { p.getColor("s"); }).find("must be a color"), std::string::npos);
  EXPECT_NE(errorOf([&] { p.getTransform("p"); }).find("must be a transform, not a point"), std::string::npos);
}

TEST(Properties, MissingRequiredKeyNamesPluginAndKey) {
  const Properties p = sample();
  const std::string e = errorOf([&] { p.getFloat("alpha"); });
  EXPECT_EQ(e, "s.xml:1:1: error: \"diffuse\" needs the parameter \"alpha\"");
  EXPECT_NE(errorOf([&] { p.type("alpha"); }).find("needs the parameter \"alpha\""), std::string::npos);
  EXPECT_NE(errorOf([&] { p.getColor("alpha"); }).find("needs the parameter"), std::string::npos);
}

TEST(Properties, UnreadKeysAreTrackedInSetOrder) {
  const Properties p = sample();
  EXPECT_EQ(p.unreadKeys(), (std::vector<std::string>{"b", "i", "f", "s", "c", "p", "v", "t"}));
  p.getFloat("f");
  p.getInt("i", 0);
  p.markRead("s");
  p.markRead("absent");
  EXPECT_EQ(p.unreadKeys(), (std::vector<std::string>{"b", "c", "p", "v", "t"}));
  // A getter that throws for the wrong type does not count as a read.
  errorOf([&] { p.getBool("c"); });
  EXPECT_EQ(p.unreadKeys().size(), 5u);
  // has() and type() only look.
  EXPECT_TRUE(p.has("b"));
  p.type("b");
  EXPECT_EQ(p.unreadKeys().front(), "b");
}

TEST(Properties, SettingAKeyAgainKeepsTheLastValueAndLocation) {
  Properties p("x");
  p.setFloat("a", 1, at(2, 1));
  p.setString("a", "two", at(3, 1));
  EXPECT_EQ(p.type("a"), PropertyType::String);
  EXPECT_EQ(p.getString("a"), "two");
  EXPECT_EQ(p.location("a").str(), "s.xml:3:1");
  EXPECT_EQ(p.keys(), std::vector<std::string>{"a"});
}

TEST(Properties, ValuesWithoutLocationTakeTheObjects) {
  Properties p("x");
  p.setLocation(at(10, 2));
  p.setInt("n", 1);
  EXPECT_EQ(p.location("n").str(), "s.xml:10:2");
}

TEST(Properties, ObjectsByNameKindAndOrder) {
  Properties p("shape");
  auto bsdf = std::make_shared<FakeObject>(ObjectKind::BSDF);
  auto emitter = std::make_shared<FakeObject>(ObjectKind::Emitter);
  auto bsdf2 = std::make_shared<FakeObject>(ObjectKind::BSDF);
  auto tex = std::make_shared<FakeTexture>();
  p.addChild(emitter, at(2, 1));
  p.setObject("inner", bsdf2, at(3, 1));
  p.addChild(bsdf, at(4, 1));
  p.setObject("reflectance", tex, at(5, 1));
  EXPECT_EQ(p.children(ObjectKind::BSDF), (std::vector<ObjectPtr>{bsdf2, bsdf}));
  EXPECT_EQ(p.children(ObjectKind::Emitter), std::vector<ObjectPtr>{emitter});
  EXPECT_EQ(p.getObject("reflectance"), tex);
  EXPECT_EQ(p.getObjectAs<FakeTexture>("reflectance"), tex);
  EXPECT_EQ(p.unreadKeys(), std::vector<std::string>{});
  const std::string e = errorOf([&] { p.getObjectAs<FakeTexture>("inner"); });
  EXPECT_EQ(e, "s.xml:3:1: error: \"inner\" is a bsdf, which does not fit here");
  EXPECT_EQ(p.getObjectAs<FakeTexture>("none"), nullptr);
}

TEST(Properties, FailReportsAtTheKey) {
  const Properties p = sample();
  EXPECT_EQ(errorOf([&] { p.fail("f", "must be positive"); }), "s.xml:4:3: error: \"f\": must be positive");
}

TEST(Properties, ToStringListsEveryKey) {
  const Properties p = sample();
  const std::string s = p.toString();
  EXPECT_EQ(s.rfind("diffuse {", 0), 0u) << s;
  for (const char* key : {"b=true", "i=-12", "f=0.25", "s=hello", "c=(0.1, 0.2, 0.3)", "p=(1, 2, 3)"})
    EXPECT_NE(s.find(key), std::string::npos) << key << " in " << s;
}
