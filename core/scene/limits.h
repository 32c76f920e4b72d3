// The value ranges of the .rt format (DESIGN §5), shared by the parser and the scene panel so an
// edit can never produce a value the parser rejects.
#pragma once

namespace rt::limits {

constexpr double kMaxMagnitude = 1e7;             // coordinates and sizes: |v| <= 1e7; sizes > 0
constexpr double kMinDirectionLength2 = 1e-8;     // the original's EPSILON squared: shorter is "zero"
constexpr double kFovMin = 0.0, kFovMax = 180.0;  // open interval
constexpr double kRatioMax = 1.0;                 // ratios and brightness in [0, 1]
constexpr int kColorMax = 255;                    // colour components in [0, 255]

}  // namespace rt::limits
