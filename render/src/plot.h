// A 2D plot frame: workspace metres to pixels at equal scale on both axes,
// and the axes with ticks and numeric labels.
#pragma once

#include <string>
#include <vector>

#include "painter.h"

namespace stplan::render::internal {

/// Ticks at multiples of a 1, 2 or 5 x 10^k step covering [lo, hi] with
/// about `target` intervals.
struct Ticks {
  double step = 1.0;
  std::vector<double> values;
  int decimals = 0;  ///< digits after the point that every label needs
};
Ticks niceTicks(double lo, double hi, int target);
/// "1.5", "0", "-2" (never "-0").
std::string formatNumber(double v, int decimals);

/// Sizes of plot furniture in px, scaled from an 800 px frame.
struct PlotSizes {
  explicit PlotSizes(float scale);
  float scale;
  int tick_font, axis_font, title_font, label_font, caption_font;
  float tick_len, frame_width, grid_width;
};

class PlotFrame {
 public:
  /// Fits the workspace box [min, max] (metres) into `area` (px) at equal
  /// scale, centred.
  PlotFrame(const PixelRect& area, double min_x, double min_y, double max_x, double max_y);

  Vec2 toPixel(double x, double y) const;
  float pixelsPerMetre() const { return scale_; }
  /// The workspace rectangle in pixels.
  const PixelRect& rect() const { return rect_; }

 private:
  PixelRect rect_;
  double min_x_, min_y_;
  float scale_;
};

/// Reserves room around `box` for the title, axis labels and the caption,
/// and returns the area left for the workspace rectangle.
PixelRect plotArea(Painter& painter, const PixelRect& box, const PlotSizes& sizes, double min_y, double max_y,
                   bool title, bool caption);

/// Grid, frame, ticks with labels, and the axis names "x (m)", "y (m)".
void drawAxes(Painter& painter, const PlotFrame& frame, const PlotSizes& sizes, double min_x, double min_y,
              double max_x, double max_y);

}  // namespace stplan::render::internal
