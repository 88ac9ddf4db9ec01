// Head-camera realism (issue 12 item 1) applied to one robot's rendered frames, after the
// renderer and around the YUYV packing, in the order a camera forms an image:
//   1. exposure and white balance: a per-episode log-gain error and red / blue gain errors, plus
//      a slow auto-exposure wander (an Ornstein-Uhlenbeck process of the log gain with the
//      spec's correlation time), as one gain per RGB channel; the renderer applies it to the
//      vertex colours (a global gain commutes with colour interpolation), so it costs no pixel
//      work and keeps the packer's colour cache effective;
//   2. the lens: radial distortion (hal/lens.hpp) by a nearest-pixel remap from a render made
//      with a shorter focal length, so the barrel-distorted corners still see the scene;
//   3. YUYV packing (the world's cached BT.601 packer);
//   4. motion blur: a box blur as long as the image moved during the exposure time (the
//      camera's rotation since the last frame, scaled): along the rows on the luminance (the
//      chroma, at half resolution already, is left sharp), along the columns on every byte;
//   5. vignetting: brightness and chroma scaled by 1 - v (r / r_corner)^2 (in steps of 1/256),
//      and
//   6. sensor noise: Gaussian, std dev sigma on Y and sigma / 2 on U and V, read from a seeded
//      table at a random offset per frame (the table is 2^18 values longer than a frame),
//      both in one pass over contiguous arrays that the compiler vectorises.
// The costs are in the realism benchmark (bench/world_bench.cpp, BM_WorldFrameRealism).
// The geometric remap alone is also applied to ground-truth label renders, so truth and camera
// stay pixel-aligned.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "turf/hal/kinematics.hpp"
#include "turf/hal/robot_model.hpp"
#include "turf/world/world_spec.hpp"

namespace turf::world::detail {

class YuyvPacker;

/// One robot's camera realism state: its per-episode errors, the exposure wander, the noise
/// table and the last camera pose (for motion blur). Not thread-safe.
class CameraEffects {
 public:
  /// Effects of `spec` on images of `camera`; randomness from `seed` only.
  CameraEffects(const CameraRealismSpec& spec, const hal::CameraSpec& camera, std::uint64_t seed);

  /// Intrinsics the renderer must use (a shorter focal length under barrel distortion).
  const hal::CameraIntrinsics& renderIntrinsics() const { return render_k_; }
  /// Intrinsics of the delivered image: the camera's, with the lens's k1, k2.
  const hal::CameraIntrinsics& imageIntrinsics() const { return image_k_; }

  /// Starts the frame exposed at `time_s`: advances the auto-exposure wander and returns the
  /// colour gains (red, green, blue; 256 = 1) the renderer must apply.
  std::array<std::uint16_t, 3> beginFrame(double time_s);
  /// The colour gains now, without advancing anything (for saving frames).
  std::array<std::uint16_t, 3> currentGains() const;
  /// The frame a camera delivers from the RGBA image rendered with beginFrame's gains (bottom
  /// row first, as GL reads it) with the camera at `camera_in_world`: YUYV, top row first.
  /// Advances the motion-blur pose and the noise stream.
  std::vector<std::uint8_t> finishFrame(const std::uint8_t* rgba, const hal::Pose3& camera_in_world,
                                        YuyvPacker& packer);
  /// The same image without advancing any state and without blur (for saving frames).
  std::vector<std::uint8_t> preview(const std::uint8_t* rgba, YuyvPacker& packer) const;
  /// The lens remap alone of a bottom-up RGBA image (nearest pixel; for truth renders).
  /// Returns a bottom-up RGBA image of the same size.
  std::vector<std::uint8_t> remap(const std::uint8_t* rgba) const;

 private:
  void buildRemap();
  void buildVignette();
  void buildNoise(std::mt19937_64& rng);
  std::vector<std::uint8_t> pack(const std::uint8_t* rgba, YuyvPacker& packer) const;
  void blur(std::vector<std::uint8_t>& yuyv, double shift_u_px, double shift_v_px);
  void blurRows(std::vector<std::uint8_t>& yuyv, int radius_px);
  void blurColumns(std::vector<std::uint8_t>& yuyv, int radius_px);
  void vignetteAndNoise(std::vector<std::uint8_t>& yuyv, std::uint32_t offset) const;

  CameraRealismSpec spec_;
  int width_ = 0;
  int height_ = 0;
  hal::CameraIntrinsics image_k_;
  hal::CameraIntrinsics render_k_;
  std::vector<std::uint32_t> remap_;       // output pixel (bottom-up) -> source pixel
  std::vector<std::uint8_t> darkening_;    // per YUYV byte: 256 - 256 * (1 - fall-off)
  std::vector<std::uint8_t> bias_;         // per YUYV byte: chroma's 128 - 128 * gain
  std::vector<std::uint16_t> box_levels_;  // row blur: sums of boxes 1, 2, 4, 8, 16 wide
  std::vector<std::uint16_t> box_sum_;     // row blur: each pixel's box sum
  std::vector<std::uint8_t> kept_rows_;    // column blur: the rows still needed unblurred
  std::vector<int> column_sums_;           // column blur: running sums over the rows
  std::vector<std::int8_t> noise_;         // YUYV-ordered noise, 2^18 + a frame's bytes
  double log_gain_episode_ = 0.0;          // per-episode exposure error
  double red_gain_ = 1.0;                  // per-episode white balance
  double blue_gain_ = 1.0;
  double drift_ = 0.0;  // auto-exposure wander (log gain)
  double last_time_s_ = -1.0;
  double frame_dt_s_ = 0.0;  // time since the previous frame (for blur)
  hal::Pose3 last_camera_ = hal::Pose3::Identity();
  std::mt19937_64 rng_;
};

}  // namespace turf::world::detail
