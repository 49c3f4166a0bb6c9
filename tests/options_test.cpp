#include <gtest/gtest.h>

#include "core/options.hpp"
#include "core/registry.hpp"

namespace fa {
namespace {

struct Widget {
  virtual ~Widget() = default;
  double size = 1.0;
};

TEST(Options, OverridesCreateNestedKeys) {
  YAML::Node root = YAML::Load("segmenter: {name: feature, alpha: 1.1}");
  apply_override(root, "segmenter.alpha=1.3");
  apply_override(root, "packer.gutter=4");
  EXPECT_DOUBLE_EQ(root["segmenter"]["alpha"].as<double>(), 1.3);
  EXPECT_EQ(root["packer"]["gutter"].as<int>(), 4);
  EXPECT_THROW(apply_override(root, "novalue"), ConfigError);
  EXPECT_THROW(apply_override(root, "segmenter.name.x=1"), ConfigError);
}

TEST(Options, ANewPluginNameStartsItsSectionAfresh) {
  YAML::Node root = YAML::Load("packer: {name: grid, resolution: 1024, mirroring: false}\n"
                               "parameterizer: {name: scaffold, metric: green-lagrange, optimizer: {name: a, x: 1}}");
  apply_override(root, "packer.name=grid");  // the same name keeps the parameters
  EXPECT_EQ(root["packer"]["resolution"].as<int>(), 1024);
  apply_override(root, "packer.name=shelf");
  apply_override(root, "packer.gutter=4");
  EXPECT_EQ(root["packer"].size(), 2u);
  EXPECT_EQ(root["packer"]["name"].as<std::string>(), "shelf");
  EXPECT_EQ(root["packer"]["gutter"].as<int>(), 4);
  apply_override(root, "parameterizer.optimizer.name=b");
  EXPECT_EQ(root["parameterizer"]["optimizer"].size(), 1u);
  EXPECT_EQ(root["parameterizer"]["metric"].as<std::string>(), "green-lagrange");
}

TEST(Options, UnknownKeysAndNamesListTheValidOnes) {
  Registry<Widget> registry;
  registry.add("box", "a box", [](OptionReader& options) {
    auto widget = std::make_unique<Widget>();
    options.read("size", widget->size);
    return widget;
  });
  EXPECT_DOUBLE_EQ(registry.create(YAML::Load("{name: box, size: 2.5}"), "widget")->size, 2.5);
  EXPECT_DOUBLE_EQ(registry.create(YAML::Load("box"), "widget")->size, 1.0);
  try {
    registry.create(YAML::Load("{name: box, sise: 2}"), "widget");
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'sise'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos);
  }
  try {
    registry.create(YAML::Load("ball"), "widget");
    FAIL() << "unknown name accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("valid names: box"), std::string::npos);
  }
  EXPECT_THROW(registry.create(YAML::Load("{name: box, size: big}"), "widget"), ConfigError);
  // A key that is a map or a list (YAML's "? key") is a ConfigError too, not yaml-cpp's bad
  // conversion (found by the configuration fuzzer).
  try {
    registry.create(YAML::Load("{name: box, ? [size, 2]: 1}"), "widget");
    FAIL() << "a list as a key accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("widget 'box': a key must be a name, not a map or a list"), std::string::npos) << e.what();
  }
}

TEST(Options, AChoiceIsReadAsItsValueAndAnyOtherNameListsTheValidOnes) {
  enum class Shape { Round, Square };
  auto read = [](const char* yaml) {
    OptionReader options(YAML::Load(yaml), "widget");
    Shape shape = Shape::Round;
    options.read_choice("shape", shape, {{"round", Shape::Round}, {"square", Shape::Square}});
    options.finish();
    return shape;
  };
  EXPECT_EQ(read("{shape: square}"), Shape::Square);
  EXPECT_EQ(read("{shape: round}"), Shape::Round);
  EXPECT_EQ(read("{}"), Shape::Round);  // absent: the default stays
  try {
    read("{shape: oval}");
    FAIL() << "unknown choice accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("widget: shape must be one of round, square; got 'oval'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read("{shape: [1, 2]}"), ConfigError);
}

}  // namespace
}  // namespace fa
