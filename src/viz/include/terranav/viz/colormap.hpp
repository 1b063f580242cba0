#pragma once
// Colour maps: a few hand-picked anchor colours (sRGB) interpolated in linear light, so the
// relative luminance between two anchors changes linearly and a map whose anchors rise in
// luminance is monotone in luminance everywhere (what an elevation map needs to read as height).

#include <string>
#include <vector>

namespace terranav::viz {

/// An sRGB colour with alpha, every channel in [0, 1].
struct Rgba {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;
};

/// Relative luminance Y (ITU-R BT.709 weights on linear-light channels) of an sRGB colour.
double relativeLuminance(const Rgba& colour);

/// sRGB channel value (0..1) to linear light.
double srgbToLinear(double channel);
/// Linear-light channel value (0..1) to sRGB.
double linearToSrgb(double channel);

/// A colour map over t in [0, 1] from anchor colours at increasing positions.
class Colormap {
 public:
  /// One anchor: position t in [0, 1] and its sRGB colour.
  struct Anchor {
    double t;
    Rgba colour;
  };

  /// Throws InputError unless there are >= 2 anchors from t = 0 to t = 1 in increasing order.
  Colormap(std::string name, std::vector<Anchor> anchors);

  /// A built-in map by name (see names()); throws InputError listing the valid names.
  static Colormap byName(const std::string& name);
  /// Names of the built-in maps.
  static std::vector<std::string> names();

  /// Colour at t (clamped to [0, 1]); interpolation in linear light between anchors.
  Rgba at(double t) const;
  /// Colour of value v on the range [min_value, max_value] (a flat range maps to t = 0.5).
  Rgba at(double value, double min_value, double max_value) const;

  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::vector<Anchor> anchors_;  ///< colours stored in linear light
};

/// A qualitative palette of distinct colours for several paths, chosen to stand out on the
/// elevation maps; index wraps around.
Rgba categoricalColour(int index);

}  // namespace terranav::viz
