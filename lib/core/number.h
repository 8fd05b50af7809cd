// The one way numbers become text and back, for every file the tool writes: shortest
// round-trip text for values (a reader gets the same double back), fixed decimals for tables.
#pragma once

#include <string>

namespace graspsynth {

/// The shortest text that reads back to exactly x ("0" for ±0; "nan", "inf", "-inf").
std::string FormatDouble(double x);

/// x with `decimals` digits after the point, for tables ("nan", "inf", "-inf" when not finite).
std::string FormatFixed(double x, int decimals);

/// Parses FormatDouble's text (and any decimal or exponent form) exactly; "nan", "inf" and
/// "-inf" as themselves. Throws std::invalid_argument unless the whole text is one number.
double ParseDouble(const std::string& text);

}  // namespace graspsynth
