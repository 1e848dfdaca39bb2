#include "core/params.h"

#include "core/mesh.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(Params, EveryNameIsUniqueAndFindable) {
    for (const Param& p : params()) {
        EXPECT_EQ(find_param(p.name), &p) << p.name;
        EXPECT_FALSE(p.meaning.empty()) << p.name;
    }
    EXPECT_EQ(find_param("no.such.key"), nullptr);
}

TEST(Params, TheLightingModelSceneAndCameraKeysExist) {
    for (const char* key :
         {"shading",          "lighting",        "exponent",      "blinn_exponent",  "viewer",         "space",
          "normal_transform", "scale",           "rotate",        "translate",       "mesh",           "tessellation",
          "lights",           "light.selected",  "light1.type",   "light1.position", "light1.attach",  "light1.color",
          "light4.type",      "light4.position", "light4.attach", "light4.color",    "material.color", "material.ka",
          "material.kd",      "material.ks",     "camera.eye",    "camera.target",   "camera.up",      "camera.fov",
          "camera.near",      "camera.far",      "background"})
        EXPECT_NE(find_param(key), nullptr) << key;
}

TEST(Params, NamesAreTheTableInOrder) {
    const std::vector<std::string> names = param_names();
    ASSERT_EQ(names.size(), params().size());
    for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], params()[i].name);
}

TEST(Params, FlagWordsAreReadAndWrittenInOnePlace) {
    for (const char* word : {"on", "true", "yes", "1", " on "}) EXPECT_EQ(parse_flag(word), true) << word;
    for (const char* word : {"off", "false", "no", "0"}) EXPECT_EQ(parse_flag(word), false) << word;
    for (const char* word : {"", "On", "2", "onn"}) EXPECT_EQ(parse_flag(word), std::nullopt) << word;
    EXPECT_EQ(format_flag(true), "on");
    EXPECT_EQ(format_flag(false), "off");
    EXPECT_EQ(find_param("show.heatmap")->accepted(), flag_accepted());
    EXPECT_EQ(flag_accepted(), "on or off (also true/false, yes/no, 1/0)");
}

TEST(Params, MeshAcceptsEveryBuiltinMeshByName) {
    const Param& mesh = *find_param("mesh");
    EXPECT_EQ(mesh.type, ParamType::Mesh);
    EXPECT_EQ(mesh.accepted(), "sphere, torus, cube, plane, teapot or a path to an .obj file");
    for (const std::string& name : builtin_mesh_names()) {
        EXPECT_NE(mesh.accepted().find(name), std::string::npos) << name;
        LabState s;
        EXPECT_FALSE(mesh.parse(s, name)) << name;
        EXPECT_EQ(s.mesh, name);
    }
}

TEST(Params, SetsEachType) {
    LabState s;
    EXPECT_FALSE(apply_assignment(s, "shading=flat"));
    EXPECT_EQ(s.shading, Shading::Flat);
    EXPECT_FALSE(apply_assignment(s, "lighting = blinn-phong"));
    EXPECT_EQ(s.lighting, Lighting::BlinnPhong);
    EXPECT_FALSE(apply_assignment(s, "exponent=12.5"));
    EXPECT_EQ(s.exponent, 12.5f);
    EXPECT_FALSE(apply_assignment(s, "tessellation=7"));
    EXPECT_EQ(s.tessellation, 7);
    EXPECT_FALSE(apply_assignment(s, "scale=1,0,-2"));
    EXPECT_EQ(s.scale, glm::vec3(1, 0, -2));
    EXPECT_FALSE(apply_assignment(s, "light1.attach=camera"));
    EXPECT_EQ(s.lights[0].attach, LightAttach::Camera);
    EXPECT_FALSE(apply_assignment(s, "light3.type=directional"));
    EXPECT_EQ(s.lights[2].type, LightType::Directional);
    EXPECT_FALSE(apply_assignment(s, "lights=3"));
    EXPECT_EQ(s.light_count, 3);
    EXPECT_FALSE(apply_assignment(s, "mesh=teapot"));
    EXPECT_EQ(s.mesh, "teapot");
}

TEST(Params, RejectsWithAMessageNamingKeyAndAcceptedValues) {
    LabState s;
    const LabState before = s;
    EXPECT_EQ(apply_assignment(s, "shading=gourad").value(),
              "shading: 'gourad' is not accepted: expected one of flat, gouraud, phong");
    EXPECT_EQ(apply_assignment(s, "exponent=0").value(),
              "exponent: '0' is not accepted: expected a number in [1, 2048]");
    EXPECT_EQ(apply_assignment(s, "material.ks=nan").value(),
              "material.ks: 'nan' is not accepted: expected a number in [0, 1]");
    EXPECT_EQ(apply_assignment(s, "scale=1,2").value(),
              "scale: '1,2' is not accepted: expected three numbers x,y,z, each in [-10, 10]");
    EXPECT_EQ(apply_assignment(s, "tessellation=2.5").value(),
              "tessellation: '2.5' is not accepted: expected an integer in [3, 512]");
    EXPECT_EQ(apply_assignment(s, "colour=1").value(),
              "unknown key 'colour' (see `shadelab params` for the accepted keys)");
    EXPECT_EQ(apply_assignment(s, "shading").value(),
              "'shading' is not KEY=VALUE (see `shadelab params` for the keys)");
    EXPECT_TRUE(apply_assignment(s, "scale=1,2,3,4"));
    EXPECT_TRUE(apply_assignment(s, "scale=1,,3"));
    EXPECT_TRUE(apply_assignment(s, "light1.color=1,1,2"));
    EXPECT_EQ(apply_assignment(s, "lights=5").value(), "lights: '5' is not accepted: expected an integer in [1, 4]");
    EXPECT_EQ(apply_assignment(s, "light2.type=spot").value(),
              "light2.type: 'spot' is not accepted: expected one of point, directional");
    EXPECT_EQ(apply_assignment(s, "light5.color=1,1,1").value(),
              "unknown key 'light5.color' (see `shadelab params` for the accepted keys)");
    EXPECT_EQ(s, before) << "a rejected value must leave the state untouched";
}

TEST(Params, TheOneLightsOldKeysSayWhatTheyAreNow) {
    LabState s;
    for (const char* field : {"position", "attach", "color"}) {
        const std::string old_key = std::string("light.") + field;
        EXPECT_EQ(apply_assignment(s, old_key + "=1,1,1").value(),
                  "unknown key '" + old_key + "' (the lights are numbered since there can be 4: it is light1." + field +
                      " now, and light2 .. light4 are the others)");
    }
    EXPECT_EQ(renamed_key("light.selected"), std::nullopt);
    EXPECT_EQ(renamed_key("lights"), std::nullopt);
}

TEST(Params, FormatRoundTripsExactly) {
    LabState s;
    s.exponent = 1.0f / 3.0f * 100.0f;
    s.scale = {0.1f, -7.123456789f, 0.0f};
    s.camera.fov = 33.3f;
    s.shading = Shading::Gouraud;
    s.mesh = "models/bunny.obj";
    s.lights[0].attach = LightAttach::Object;
    s.lights[3] = Light{LightType::Directional, {-0.25f, 1.0f / 3.0f, 2.0f}, LightAttach::Camera, {0.1f, 0.2f, 0.3f}};
    s.light_count = 4;
    s.selected_light = 3;
    LabState read_back;
    EXPECT_TRUE(apply_state_text(read_back, format_state(s), "state").empty());
    EXPECT_EQ(read_back, s);
}

TEST(Params, StateTextReportsFileAndLine) {
    LabState s;
    const auto errors = apply_state_text(s, "# a comment\n\nshading=flat  # trailing\nspace=screen\nfoo=1\n",
                                         "my.state");
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_EQ(errors[0],
              "my.state:4: space: 'screen' is not accepted: expected one of object, world, eye, clip, tangent");
    EXPECT_EQ(errors[1], "my.state:5: unknown key 'foo' (see `shadelab params` for the accepted keys)");
    EXPECT_EQ(s.shading, Shading::Flat);
}

TEST(Params, ValidateCatchesRelationsBetweenParameters) {
    LabState s;
    EXPECT_TRUE(validate(s).empty());
    s.camera.near = 10;
    s.camera.far = 5;
    s.camera.target = s.camera.eye;
    const auto errors = validate(s);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("camera.near"), std::string::npos);
    EXPECT_NE(errors[1].find("camera.eye and camera.target"), std::string::npos);
    LabState t;
    t.camera.up = {0, 0, 1};  // parallel to the default view direction
    EXPECT_EQ(validate(t).size(), 1u);
    LabState lights;
    lights.light_count = 2;
    lights.selected_light = 2;
    EXPECT_TRUE(validate(lights).empty());
    lights.selected_light = 3;
    EXPECT_EQ(validate(lights), std::vector<std::string>{"light.selected (3) must be at most lights (2)"});
}

TEST(Params, FloatTextIsShortestExact) {
    EXPECT_EQ(format_float(0.1f), "0.1");
    EXPECT_EQ(format_float(2.0f), "2");
    EXPECT_EQ(parse_float(format_float(1.0f / 7.0f)).value(), 1.0f / 7.0f);
    EXPECT_FALSE(parse_float("1e999"));
    EXPECT_FALSE(parse_float("inf"));
    EXPECT_FALSE(parse_float("1.0x"));
    EXPECT_EQ(parse_float(" +2.5 ").value(), 2.5f);
}

TEST(Params, CommaListJoinsWords) {
    EXPECT_EQ(comma_list({}), "");
    EXPECT_EQ(comma_list({"flat"}), "flat");
    EXPECT_EQ(comma_list({"flat", "gouraud", "phong"}), "flat, gouraud, phong");
}
