/// @file renderer.h
/// Off-screen top-down pictures of a simulation in the look of the paper's
/// Fig. 4: white background, obstacles and walls black, humans as blue discs
/// with a red heading marker, the robot as a blue polygon (pointing along its
/// heading) on a light blue disc, sonar cones, PIR fields of view, optional
/// zone colouring from a Perception, the trajectory trail, the goal and the sim
/// time. PNG snapshots, MJPG .avi video and a whole-run trajectory picture; no
/// display. OpenCV stays inside renderer.cpp (pimpl): includers need no OpenCV.
/// Image frame: column to the right (world x), row downwards (world -y).
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hfr::sim {

class Simulator;

/// Drawing options.
struct RenderParams
{
  double pixels_per_m = 80.0;   ///< scale [px/m], (0, 1000]
  int margin_px = 12;           ///< white border around the world [px], >= 0
  bool sonar_cones = true;      ///< beams, filled up to the measured echo
  bool pir_fov = true;          ///< field-of-view outlines, filled when triggered
  bool zones = true;            ///< zone colouring when a Perception is passed
  bool trail = true;            ///< robot trajectory so far
  bool text = true;             ///< scenario name and sim time
  bool antialias = true;        ///< smooth edges (slower)

  std::vector<std::string> validate() const;
};

/// An 8-bit RGB colour.
struct Rgb
{
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

/// Colours of the picture (tests look for them).
namespace colour {
constexpr Rgb BACKGROUND{255, 255, 255};
constexpr Rgb OBSTACLE{0, 0, 0};
constexpr Rgb HUMAN{40, 90, 210};
constexpr Rgb HUMAN_MARKER{230, 0, 0};
constexpr Rgb ROBOT_BODY{170, 215, 255};
constexpr Rgb ROBOT_POLYGON{0, 40, 200};
constexpr Rgb HEAT_SOURCE{255, 150, 40};
constexpr Rgb GOAL{0, 160, 0};
}  // namespace colour

/// Pixel position (column, row) [px].
struct Pixel
{
  int col = 0;
  int row = 0;
};

/// Renders one world size into a fixed-size image.
class Renderer
{
public:
  /// @param world_size_m world rectangle [m] (Scenario::world_size_m)
  /// @throws std::invalid_argument on invalid params or world size
  explicit Renderer(const Vec2& world_size_m, const RenderParams& params = RenderParams());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the simulator's current state. @p perception (optional, base_link
  /// zones) colours the zones around the robot by decision and p_human.
  void render(const Simulator& sim, const Perception* perception = nullptr);

  /// Draws the whole run: obstacles, the full robot and human paths, start and
  /// final poses, goal.
  void renderTrajectory(const Simulator& sim);

  /// Writes the current image as PNG. @return false if it could not be written.
  bool writePng(const std::string& file) const;

  /// Opens an MJPG .avi video of @p fps frames per second (fps = frames per sim
  /// second plays at real time). @return false if the writer cannot open.
  bool openVideo(const std::string& file, double fps);
  /// Appends the current image to the open video. @return false if none is open.
  bool writeVideoFrame();
  /// Finishes the video file (also done by the destructor).
  void closeVideo();
  bool videoOpen() const;

  int width() const;   ///< [px]
  int height() const;  ///< [px]
  /// Colour of the current image at (col, row); black outside the image.
  Rgb pixel(int col, int row) const;
  /// Where a world point lands [px] (rounded).
  Pixel toPixel(const Vec2& world_m) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hfr::sim
