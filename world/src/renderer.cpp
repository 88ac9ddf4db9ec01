// OSMesa context management, matrices from intrinsics and camera pose, draw and read-back.
#include "renderer.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace turf::world::detail {

struct Renderer::Context {
  OSMesaContext gl = nullptr;
};

std::array<double, 16> projectionFromIntrinsics(const hal::CameraIntrinsics& k, int width,
                                                int height, double near_m, double far_m) {
  // Window x = u + 0.5 and window y = height - 0.5 - v for pixel centre (u, v), top-left origin.
  std::array<double, 16> m{};
  m[0] = 2.0 * k.fx_px / width;
  m[8] = 1.0 - 2.0 * (k.cx_px + 0.5) / width;
  m[5] = 2.0 * k.fy_px / height;
  m[9] = 1.0 - 2.0 * (height - 0.5 - k.cy_px) / height;
  m[10] = -(far_m + near_m) / (far_m - near_m);
  m[14] = -2.0 * far_m * near_m / (far_m - near_m);
  m[11] = -1.0;
  return m;
}

std::array<double, 16> viewFromCamera(const hal::Pose3& camera_in_world) {
  Eigen::Matrix4d axes = Eigen::Matrix4d::Zero();  // camera -> GL eye axes
  axes(0, 1) = -1.0;
  axes(1, 2) = 1.0;
  axes(2, 0) = -1.0;
  axes(3, 3) = 1.0;
  const Eigen::Matrix4d view = axes * camera_in_world.inverse().matrix();
  std::array<double, 16> m{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) m[c * 4 + r] = view(r, c);
  }
  return m;
}

Renderer::Renderer(int width, int height)
    : ctx_(new Context),
      width_(width),
      height_(height),
      framebuffer_(static_cast<std::size_t>(width) * height * 4),
      readback_(framebuffer_.size()) {
  ctx_->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx_->gl) {
    delete ctx_;
    throw std::runtime_error("turf::world: OSMesaCreateContextExt failed");
  }
  makeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!renderer) {
    OSMesaDestroyContext(ctx_->gl);
    delete ctx_;
    throw std::runtime_error("turf::world: no GL_RENDERER from the OSMesa context");
  }
  name_ = renderer;
}

Renderer::~Renderer() {
  if (OSMesaGetCurrentContext() == ctx_->gl) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx_->gl);
  delete ctx_;
}

void Renderer::makeCurrent() {
  // Several worlds may share a thread: bind ours unless it is already bound.
  if (OSMesaGetCurrentContext() == ctx_->gl) return;
  if (!OSMesaMakeCurrent(ctx_->gl, framebuffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("turf::world: OSMesaMakeCurrent failed");
  }
}

void Renderer::draw(const std::vector<Vertex>& v, int first, int count, RenderMode mode,
                    const std::vector<std::array<std::uint8_t, 4>>* colours) {
  if (count <= 0) return;
  const auto* base = reinterpret_cast<const std::uint8_t*>(v.data());
  const std::size_t colour_offset =
      mode == RenderMode::Shaded ? offsetof(Vertex, shaded) : offsetof(Vertex, label);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), base + offsetof(Vertex, x));
  if (colours != nullptr && mode == RenderMode::Shaded) {
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours->data());
  } else {
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), base + colour_offset);
  }
  glDrawArrays(GL_TRIANGLES, first, count);
}

const std::vector<std::array<std::uint8_t, 4>>* Renderer::exposed(
    const std::vector<Vertex>& v, const std::array<std::uint16_t, 3>& gain_q8, int slot) {
  std::vector<std::array<std::uint8_t, 4>>& out = exposed_[static_cast<std::size_t>(slot)];
  // the static meshes (slots 0, 1) keep their colours while the gains stay (the wander moves
  // them by less than 1/256 between most frames); the dynamic mesh changes every tick
  if (slot < 2 && out.size() == v.size() &&
      exposed_gain_[static_cast<std::size_t>(slot)] == gain_q8)
    return &out;
  exposed_gain_[static_cast<std::size_t>(slot)] = gain_q8;
  out.resize(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const unsigned g = (static_cast<unsigned>(v[i].shaded[c]) * gain_q8[c] + 128u) >> 8;
      out[i][c] = static_cast<std::uint8_t>(std::min(g, 255u));
    }
    out[i][3] = 255;
  }
  return &out;
}

void Renderer::render(const DrawScene& scene, const hal::Pose3& camera_in_world,
                      const hal::CameraIntrinsics& k, RenderMode mode,
                      std::vector<std::uint8_t>& rgb) {
  rgbFromRgbaBottomUp(renderRgba(scene, camera_in_world, k, mode), width_, height_, rgb);
}

void rgbFromRgbaBottomUp(const std::uint8_t* rgba, int width, int height,
                         std::vector<std::uint8_t>& rgb) {
  rgb.resize(static_cast<std::size_t>(width) * height * 3);
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* src = rgba + static_cast<std::size_t>(height - 1 - row) * width * 4;
    std::uint8_t* dst = rgb.data() + static_cast<std::size_t>(row) * width * 3;
    for (int col = 0; col < width; ++col) {
      dst[3 * col + 0] = src[4 * col + 0];
      dst[3 * col + 1] = src[4 * col + 1];
      dst[3 * col + 2] = src[4 * col + 2];
    }
  }
}

const std::uint8_t* Renderer::renderRgba(const DrawScene& scene, const hal::Pose3& camera_in_world,
                                         const hal::CameraIntrinsics& k, RenderMode mode) {
  makeCurrent();
  glViewport(0, 0, width_, height_);
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  if (mode == RenderMode::Shaded) {
    glClearColor(kBackgroundRgb[0] / 255.0f, kBackgroundRgb[1] / 255.0f, kBackgroundRgb[2] / 255.0f,
                 1.0f);
  } else {
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);  // TruthLabel::Unknown
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const auto proj = projectionFromIntrinsics(k, width_, height_, kNear_m, kFar_m);
  const auto view = viewFromCamera(camera_in_world);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(proj.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  constexpr std::array<std::uint16_t, 3> kUnitGains{256, 256, 256};
  const bool gained = scene.colour_gain_q8 != nullptr && *scene.colour_gain_q8 != kUnitGains &&
                      mode == RenderMode::Shaded;
  const auto colours = [&](const std::vector<Vertex>& v, int slot) {
    return gained ? exposed(v, *scene.colour_gain_q8, slot) : nullptr;
  };
  if (scene.ground)
    draw(*scene.ground, 0, static_cast<int>(scene.ground->size()), mode, colours(*scene.ground, 0));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  if (scene.solids)
    draw(*scene.solids, 0, static_cast<int>(scene.solids->size()), mode, colours(*scene.solids, 1));
  if (scene.dynamic) {
    const auto* dynamic_colours = colours(*scene.dynamic, 2);
    for (const auto& [first, count] : scene.dynamic_ranges)
      draw(*scene.dynamic, first, count, mode, dynamic_colours);
  }

  // Read back, bottom row first
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
  return readback_.data();
}

}  // namespace turf::world::detail
