// Hair in long strands (issue 38, part 3): streamlines traced along the photo's hair orientation field
// inside the parsed hair, spaced by the hair's darkness, and drawn among the network's own hair lines.
// The synthesized sketch draws hair as the outlines of light and dark patches; the paper's artists
// draw long flowing strands. The field is the structure tensor's (the direction of least change of
// the photo's gray, smoothed over tensor_sigma_px); its coherence says where the hair shows a
// direction at all. Streamlines are spaced as Jobard and Lefer space them: a seed needs its whole
// separation free of other strands and of the sketch's ink, and a strand stops where it comes nearer
// than stop_ratio of that to either, so strands run between the network's lines and end on them.
// Units: aligned-photo pixels (512 across; about 0.23 mm each as drawn by default).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace aisketch {

// Where the hair's inner lines come from. network: as synthesis drew them; strands: the network's
// lines with strands traced between them; traced: the network's lines inside the hair (all but a band
// along its outline) cleared, then strands traced.
enum class HairSource { network, strands, traced };
inline constexpr HairSource kDefaultHairSource = HairSource::network;
HairSource parse_hair_source(const std::string& name);  // "network", "strands" or "traced"; InputError otherwise
const std::vector<std::string>& hair_source_names();    // in enum order
std::string to_string(HairSource source);

struct HairStrandOptions {
  double tensor_sigma_px = 4.0;   // the structure tensor's smoothing
  double min_separation_px = 12;  // between strands in the darkest hair
  double max_separation_px = 30;  // in the lightest
  double stop_ratio = 0.5;        // a strand stops nearer than this share of its separation to others
  double min_length_px = 45;      // shorter streamlines are not drawn (about 10 mm)
  double max_length_px = 600;     // one strand's length at most
  double min_coherence = 0.2;     // (λ1 − λ2)/(λ1 + λ2) below which the hair shows no direction
  double max_turn_deg = 20;       // a turn of the field sharper than this within one step ends a strand
  int inset_px = 4;               // strands stay this far inside the hair's outline
  int outline_band_px = 8;        // traced keeps the network's ink within this of the hair's outline
  int line_px = 2;                // the strands' drawn width
};

struct HairStrandStats {
  int strands = 0;       // drawn
  double length_px = 0;  // their total length
  int cleared_px = 0;    // network ink cleared (traced)
};

// One traced strand, for tests and pictures: points along it, one pixel apart.
using Strand = std::vector<cv::Point2f>;

// The streamlines for `hair` (CV_8UC1, 255 on the hair, the photo's size) in the photo `aligned_bgr`,
// spaced against the ink of `sketch` (CV_8UC1, 0 ink; may be empty for none).
std::vector<Strand> trace_hair_strands(const cv::Mat& aligned_bgr, const cv::Mat& hair, const cv::Mat& sketch,
                                       const HairStrandOptions& options = {});

// Draws the strands into `sketch` (CV_8UC1, 0 ink, 255 paper, the photo's size); traced first clears
// the network's inner hair lines. network, or inputs that do not match, change nothing.
HairStrandStats draw_hair_strands(cv::Mat& sketch, const cv::Mat& aligned_bgr, const cv::Mat& hair, HairSource mode,
                                  const HairStrandOptions& options = {});

}  // namespace aisketch
