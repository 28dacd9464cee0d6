#pragma once
// Shared fixtures of the output tests: a small hand-built scene with fields of every type and a
// tool, and a scratch directory removed after each test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "framework/body.hpp"
#include "framework/scene.hpp"
#include "framework/tool.hpp"

namespace tlsph::testing {

// A fresh directory per test, under the system temporary directory.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("tlsph_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

  // Every leftover temporary ("*.tmp-*") below the directory.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::recursive_directory_iterator(path_))
      if (e.path().filename().string().find(".tmp-") != std::string::npos)
        found.push_back(e.path().string());
    return found;
  }

 private:
  std::filesystem::path path_;
};

// A body of n particles on a line, moved away from its reference positions, with one output
// field of every type (values chosen so that every component differs and none is round in
// binary) and one field that is not written to frames.
inline std::unique_ptr<Body> makeBody(const std::string& name, std::size_t n) {
  ParticleCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.X.push_back(Vec3(0.001 * i, 0.0, 0.0));
    cloud.V.push_back(1e-9);
  }
  Input material = Input::loadString("name: steel\ndensity: 7800\n").validated(Body::materialSchema());
  auto body = std::make_unique<Body>(name, cloud, 0.001, 1.5, KernelType::WendlandC2, material,
                                     293.15);
  auto& T = body->fields.declare<Real>("temperature", "thermal", "K", 0.0);
  auto& v = body->fields.declare<Vec3>("velocity", "mechanics", "m/s", Vec3::Zero());
  auto& F = body->fields.declare<Mat3>("deformation_gradient", "mechanics", "1", Mat3::Zero());
  auto& id = body->fields.declare<Index>("material_id", "mechanics", "1", 0);
  auto& hidden = body->fields.declare<Real>("scratch", "mechanics", "1", 0.0, false);
  for (std::size_t i = 0; i < n; ++i) {
    const Real s = static_cast<Real>(i) + 0.1;
    body->x()[i] = body->X()[i] + Vec3(1e-4 / 3.0 * s, -2e-5 * s, 7e-6 * s);
    T[i] = 293.15 + s / 3.0;
    v[i] = Vec3(s, -2.0 * s, s / 7.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) F[i](r, c) = (r == c ? 1.0 : 0.0) + (3 * r + c + 1) * s / 11.0;
    id[i] = static_cast<Index>(10 * i + 1);
    hidden[i] = -s;
  }
  return body;
}

inline std::unique_ptr<Tool> makeTool(const std::string& name) {
  Input raw = Input::loadString("type: plane\nname: " + name +
                                "\nvelocity: [0, 0, -2.5]\npoint: [0, 0, 0.01]\nnormal: [0, 0, -1]\n");
  return ToolRegistry::instance().create(raw);
}

// Two bodies and a tool that has moved and carries a force, at t = 1.25e-5 s, step 42.
inline Scene makeScene(std::size_t n = 5) {
  Scene scene;
  scene.bodies.push_back(makeBody("billet", n));
  scene.bodies.push_back(makeBody("die", n + 2));
  scene.tools.push_back(makeTool("punch"));
  scene.tools[0]->move(1e-6 / 3.0);
  scene.tools[0]->force = Vec3(0.1, -2.0 / 3.0, 1234.5678);
  scene.tools[0]->work = 0.3;
  scene.time = 1.25e-5 / 3.0;
  scene.step = 42;
  return scene;
}

}  // namespace tlsph::testing
