// The viewer's parameter changes: parsing --set's text, and which instances
// an edit reaches.
#include "runtime/scene/parameter_edit.h"

#include <gtest/gtest.h>

namespace shadetree::scene {
namespace {

ParameterEdit parsed(const std::string& text) {
    ParameterEdit e;
    std::string error;
    EXPECT_TRUE(parseParameterEdit(text, e, error)) << error;
    return e;
}

std::string refused(const std::string& text) {
    ParameterEdit e;
    std::string error;
    EXPECT_FALSE(parseParameterEdit(text, e, error)) << text;
    return error;
}

TEST(ParameterEdit, ParsesTargetsTypesAndValues) {
    ParameterEdit e = parsed("light 2 intensity=0.5");
    EXPECT_EQ(e.target, ParameterEdit::Target::Light);
    EXPECT_EQ(e.which, "2");
    EXPECT_EQ(e.name, "intensity");
    EXPECT_EQ(e.numbers, std::vector<double>{0.5});
    EXPECT_FALSE(e.type);
    e = parsed("light key point from=0 1 -2");
    EXPECT_EQ(e.type, ValueType::Point);
    EXPECT_EQ(e.numbers, (std::vector<double>{0, 1, -2}));
    e = parsed("surface paintedplastic texturename=grid.tex");
    EXPECT_EQ(e.strings, std::vector<std::string>{"grid.tex"});
    EXPECT_EQ(parsed("displacement bumpy Km=0.2").target, ParameterEdit::Target::Displacement);
    e = parsed("light 3 off");
    EXPECT_EQ(e.lightOn, false);
    EXPECT_TRUE(e.name.empty());
    EXPECT_EQ(parsed("light fill on").lightOn, true);
    EXPECT_FALSE(parsed("light 2 intensity=0.5").lightOn);
}

TEST(ParameterEdit, SaysWhatIsWrong) {
    EXPECT_NE(refused("light 2").find("NAME=VALUE"), std::string::npos);
    EXPECT_NE(refused("camera 2 fov=30").find("is not light, surface"), std::string::npos);
    EXPECT_NE(refused("light 2 colour lightcolor=1 1 1").find("not NAME=VALUE nor a type"), std::string::npos);
    EXPECT_NE(refused("light 2 intensity=1 2").find("1 number"), std::string::npos);
    EXPECT_NE(refused("light 2 color lightcolor=1").find("3"), std::string::npos);
    EXPECT_NE(refused("light 2 from=0 x 1").find("'x' is not a number"), std::string::npos);
    EXPECT_NE(refused("light 2 intensity=").find("needs a name and a value"), std::string::npos);
    EXPECT_NE(refused("surface plastic off").find("not NAME=VALUE nor a type"), std::string::npos);  // lights only
}

TEST(ParameterEdit, ReachesTheNamedInstancesOnly) {
    Frame frame;
    Light key;
    key.handle = "key";
    key.shader.name = "pointlight";
    key.shader.params.push_back({"intensity", ValueType::Float, StorageClass::Uniform, 1, {1.0}, {}, {}});
    Light fill = key;
    fill.handle = "fill";
    frame.lights = {key, fill};
    // Two primitives sharing one plastic, one with matte.
    auto plastic = std::make_shared<ShaderInstance>();
    plastic->name = "plastic";
    auto shared = std::make_shared<Attributes>();
    shared->surface = plastic;
    auto other = std::make_shared<Attributes>();
    other->surface = std::make_shared<ShaderInstance>(ShaderInstance{ShaderKind::Surface, "matte", {}, Matrix(1.0), {}});
    frame.primitives.resize(3);
    frame.primitives[0].attributes = shared;
    frame.primitives[1].attributes = shared;
    frame.primitives[2].attributes = other;

    EXPECT_EQ(applyParameterEdit(frame, parsed("light key intensity=0.25")), 1);
    EXPECT_EQ(frame.lights[0].shader.params[0].numbers, std::vector<double>{0.25});
    EXPECT_EQ(frame.lights[1].shader.params[0].numbers, std::vector<double>{1.0});

    EXPECT_EQ(applyParameterEdit(frame, parsed("surface plastic Kd=0.3")), 1);
    const ShaderInstance& edited = *frame.primitives[0].attributes->surface;
    ASSERT_EQ(edited.params.size(), 1u);
    EXPECT_EQ(edited.params[0].name, "Kd");
    EXPECT_EQ(edited.params[0].type, ValueType::Float);
    EXPECT_EQ(frame.primitives[0].attributes, frame.primitives[1].attributes);  // still shared
    EXPECT_TRUE(plastic->params.empty());  // the scene's own instance is left as it was
    EXPECT_TRUE(frame.primitives[2].attributes->surface->params.empty());
    EXPECT_EQ(applyParameterEdit(frame, parsed("surface nosuch Kd=1")), 0);
    EXPECT_EQ(applyParameterEdit(frame, parsed("light nosuch intensity=1")), 0);
}

TEST(ParameterEdit, SwitchesALightOffAndBackAsTheRibHadIt) {
    Frame rib;
    for (const char* handle : {"key", "fill"}) {
        Light l;
        l.id = int(rib.lights.size());
        l.handle = handle;
        rib.lights.push_back(l);
    }
    auto lit = std::make_shared<Attributes>();  // both lights (by default)
    auto unlit = std::make_shared<Attributes>();
    unlit->lightsOn = {false, true};  // the RIB's Illuminate "key" 0
    rib.primitives.resize(2);
    rib.primitives[0].attributes = lit;
    rib.primitives[1].attributes = unlit;
    Frame frame = rib;
    ASSERT_TRUE(switchLight(frame, rib, "key", false));
    for (const Primitive& p : frame.primitives) EXPECT_FALSE(p.attributes->lightsOn.at(0));
    EXPECT_TRUE(frame.primitives[0].attributes->lightsOn.at(1));  // fill as it was
    ASSERT_TRUE(switchLight(frame, rib, "key", true));
    EXPECT_TRUE(frame.primitives[0].attributes->lightsOn.at(0));
    EXPECT_FALSE(frame.primitives[1].attributes->lightsOn.at(0));  // off in the RIB: stays off
    EXPECT_FALSE(switchLight(frame, rib, "nosuch", false));
    EXPECT_TRUE(lit->lightsOn.empty());  // the RIB's attributes are left as they were
}

}  // namespace
}  // namespace shadetree::scene
