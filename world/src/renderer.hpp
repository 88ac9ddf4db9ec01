// Headless CPU renderer of the head cameras: one OSMesa (Mesa llvmpipe) context per World,
// legacy fixed-function GL with client vertex arrays and no GL lighting (colours are
// pre-shaded per vertex, see mesh.hpp). Per camera: a pinhole projection built from the
// intrinsics (OpenCV-style pixel centres, near 0.02 m, far 20 m), the view from the camera
// pose (camera x optical axis, y left, z up -> GL eye: x right = -y, y up = z, -z forward = x).
// The ground layer (carpet, then lines) is drawn first without depth test in painter's
// order (no z-fighting between lines and carpet), then solids and bodies with depth test.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mesh.hpp"
#include "turf/hal/kinematics.hpp"
#include "turf/hal/types.hpp"

namespace turf::world::detail {

/// Which colour of the vertices to draw.
enum class RenderMode : std::uint8_t { Shaded, Truth };

/// What to draw for one camera: vertex arrays and, for the dynamic one, index ranges.
struct DrawScene {
  const std::vector<Vertex>* ground = nullptr;      ///< drawn first, no depth test
  const std::vector<Vertex>* solids = nullptr;      ///< static solids, depth tested
  const std::vector<Vertex>* dynamic = nullptr;     ///< robots and ball, depth tested
  std::vector<std::pair<int, int>> dynamic_ranges;  ///< (first, count) ranges of `dynamic`
  /// Camera exposure and white balance as gains on the shaded colours (red, green, blue; 256 =
  /// 1.0; null or all 256: none). A global gain commutes with the rasteriser's colour
  /// interpolation, so it is applied to the vertex colours instead of to every pixel.
  const std::array<std::uint16_t, 3>* colour_gain_q8 = nullptr;
};

/// One OSMesa context and its framebuffer. Not thread-safe.
class Renderer {
 public:
  /// Near and far clip distances, m.
  static constexpr double kNear_m = 0.02;
  static constexpr double kFar_m = 20.0;

  /// Creates the context for images up to width x height; throws std::runtime_error on failure.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// GL_RENDERER of the context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& name() const { return name_; }
  /// Renders one camera into `rgb` (width * height * 3 bytes, top row first).
  void render(const DrawScene& scene, const hal::Pose3& camera_in_world,
              const hal::CameraIntrinsics& k, RenderMode mode, std::vector<std::uint8_t>& rgb);
  /// Renders one camera and returns its RGBA pixels (width * height * 4 bytes, bottom row
  /// first, as GL reads them), valid until the next call; no conversion.
  const std::uint8_t* renderRgba(const DrawScene& scene, const hal::Pose3& camera_in_world,
                                 const hal::CameraIntrinsics& k, RenderMode mode);

 private:
  void makeCurrent();
  void draw(const std::vector<Vertex>& v, int first, int count, RenderMode mode,
            const std::vector<std::array<std::uint8_t, 4>>* colours = nullptr);
  const std::vector<std::array<std::uint8_t, 4>>* exposed(
      const std::vector<Vertex>& v, const std::array<std::uint16_t, 3>& gain_q8, int slot);
  struct Context;
  Context* ctx_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> framebuffer_;  // RGBA, bottom row first (GL convention)
  std::vector<std::uint8_t> readback_;
  std::array<std::vector<std::array<std::uint8_t, 4>>, 3> exposed_;  // gained vertex colours
  std::array<std::array<std::uint16_t, 3>, 3> exposed_gain_{};       // the gains they hold
  std::string name_;
};

/// RGB image, top row first, from an RGBA image stored bottom row first (as GL reads it back).
void rgbFromRgbaBottomUp(const std::uint8_t* rgba, int width, int height,
                         std::vector<std::uint8_t>& rgb);

/// Column-major GL projection matrix from pinhole intrinsics (pixel (0,0) = top-left centre).
std::array<double, 16> projectionFromIntrinsics(const hal::CameraIntrinsics& k, int width,
                                                int height, double near_m, double far_m);
/// Column-major GL modelview matrix of a camera pose (camera: x forward, y left, z up).
std::array<double, 16> viewFromCamera(const hal::Pose3& camera_in_world);

/// Sky / background colour of camera images.
inline constexpr std::array<std::uint8_t, 3> kBackgroundRgb{150, 160, 175};

}  // namespace turf::world::detail
