#include "features/feature_option_tables.h"

#include "util/option_builders.h"

namespace hl {

namespace {

const char* const kOpenCv = "OpenCV default";
const char* const kOurs = "HomingLab";

bool isSift(const ExtractorOptions& o) { return o.name == "sift" || o.name == "sift-upright"; }

OptionTable<ExtractorOptions> makeExtractorTable() {
  OptionTable<ExtractorOptions> t;
  OptionTableBuilder<ExtractorOptions> b(t, "extractor");
  b.choice("name", HL_OPTION(o.name), extractorNames(),
           {.help = "feature extractor (sift-upright: the omnidirectional papers' choice)",
            .source = "Goedemé et al. 2005, II-A",
            .flag = "--features",
            .label = "Extractor"});
  b.integer("max_features", HL_OPTION(o.max_features),
            {.help = "strongest features kept per view (shared between a strip's sub-images), 0 = all",
             .source = kOurs,
             .flag = "--max-features",
             .label = "Max features (0 = all)"},
            0);
  const auto sift = [](const ExtractorOptions& o) { return isSift(o); };
  b.integer("sift_octave_layers", HL_OPTION(o.sift_octave_layers),
            {.help = "SIFT layers per octave", .source = "Lowe 2004; OpenCV default", .label = "SIFT octave layers"}, 1,
            10)
      .applies = sift;
  b.number("sift_contrast_threshold", HL_OPTION(o.sift_contrast_threshold),
           {.help = "SIFT: DoG contrast below which an extremum is dropped",
            .source = "Lowe 2004; OpenCV default",
            .label = "SIFT contrast threshold"},
           0)
      .applies = sift;
  b.number("sift_edge_threshold", HL_OPTION(o.sift_edge_threshold),
           {.help = "SIFT: principal curvature ratio above which an edge response is dropped",
            .source = "Lowe 2004; OpenCV default",
            .label = "SIFT edge threshold"},
           0)
      .applies = sift;
  b.number("sift_sigma", HL_OPTION(o.sift_sigma),
           {.help = "SIFT: Gaussian of the first octave",
            .source = "Lowe 2004; OpenCV default",
            .unit = "px",
            .label = "SIFT sigma"},
           0)
      .applies = sift;
  const auto orb = [](const ExtractorOptions& o) { return o.name == "orb"; };
  b.integer("orb_levels", HL_OPTION(o.orb_levels),
            {.help = "ORB pyramid levels", .source = kOpenCv, .label = "ORB levels"}, 1, 20)
      .applies = orb;
  b.number("orb_scale_factor", HL_OPTION(o.orb_scale_factor),
           {.help = "ORB scale between pyramid levels", .source = kOpenCv, .label = "ORB scale factor"}, 1, 4)
      .applies = orb;
  b.integer("orb_fast_threshold", HL_OPTION(o.orb_fast_threshold),
            {.help = "ORB FAST intensity threshold", .source = kOpenCv, .label = "ORB FAST threshold"}, 1, 254)
      .applies = orb;
  b.number("akaze_threshold", HL_OPTION(o.akaze_threshold),
           {.help = "AKAZE detector response threshold", .source = kOpenCv, .label = "AKAZE threshold"}, 0)
      .applies = [](const ExtractorOptions& o) { return o.name == "akaze"; };
  const auto segments = [](const ExtractorOptions& o) { return o.name == "column-segments"; };
  b.number("segment_min_gradient", HL_OPTION(o.segment_min_gradient),
           {.help = "column segments: a gradient maximum below this is no edge",
            .source = "Goedemé et al. 2005, II-A-2",
            .unit = "grey levels/px",
            .label = "Segment min gradient"},
           0)
      .applies = segments;
  b.integer("segment_min_length", HL_OPTION(o.segment_min_length),
            {.help = "column segments: shorter segments are dropped",
             .source = "Goedemé et al. 2005, II-A-2",
             .unit = "px",
             .label = "Segment min length"},
            2)
      .applies = segments;
  b.integer("segment_column_step", HL_OPTION(o.segment_column_step),
            {.help = "column segments: pixels between scanned columns",
             .source = kOurs,
             .unit = "px",
             .label = "Segment column step"},
            1)
      .applies = segments;
  b.flag("colour", HL_OPTION(o.colour),
         {.help = "also compute colour moments per feature, for colour-enhanced matching",
          .source = "Goedemé et al. 2005, II-A-1",
          .flag = "--colour,!--no-colour",
          .label = "Colour moments"});
  b.integer("seam_margin", HL_OPTION(o.seam_margin),
            {.help = "panoramas: wrapped pixels padded each side so features match across the seam",
             .source = kOurs,
             .unit = "px",
             .label = "Seam margin"},
            0, 1024);
  return t;
}

OptionTable<MatchOptions> makeMatchTable() {
  OptionTable<MatchOptions> t;
  OptionTableBuilder<MatchOptions> b(t, "match");
  b.choice("matcher", HL_OPTION(o.matcher), {"bf", "flann"},
           {.help = "bf: exact brute force (on SIFT one SIMD pass, faster than flann at every size benchmarked); "
                    "flann: approximate (KD-trees, LSH for binary)",
            .source = kOurs,
            .flag = "--matcher",
            .label = "Matcher"});
  b.number("ratio", HL_OPTION(o.ratio),
           {.help = "Lowe's ratio test threshold, 1 = off (0.6: the original HSV code)",
            .source = "Lowe 2004; Fang & Lyons 2018",
            .flag = "--ratio",
            .label = "Ratio test"},
           0, 1);
  b.flag("mutual", HL_OPTION(o.mutual),
         {.help = "keep only matches that are each other's best",
          .source = kOurs,
          .flag = "--mutual,!--no-mutual",
          .label = "Mutual check"});
  b.number("max_colour_distance", HL_OPTION(o.max_colour_distance),
           {.help = "> 0: drop matches whose colour moments differ more (needs extractor.colour)",
            .source = "Goedemé et al. 2005, II-A-1",
            .flag = "--colour-distance",
            .label = "Max colour distance (0 = off)"},
           0);
  b.choice("geometric", HL_OPTION(o.geometric), {"none", "epipolar"},
           {.help = "geometric verification: epipolar RANSAC on the views' unit rays",
            .source = kOurs,
            .flag = "--geometric",
            .label = "Geometric check"});
  const auto epipolar = [](const MatchOptions& o) { return o.geometric == "epipolar"; };
  b.number("epipolar_threshold_deg", HL_OPTION(o.epipolar_threshold_deg),
           {.help = "angular residual of an inlier, ray to epipolar plane",
            .source = kOurs,
            .unit = "°",
            .label = "Epipolar threshold"},
           0, 90)
      .applies = epipolar;
  b.integer("ransac_iterations", HL_OPTION(o.ransac_iterations),
            {.help = "8-point samples drawn (always all of them)", .source = kOurs, .label = "RANSAC iterations"}, 1,
            1000000)
      .applies = epipolar;
  b.integer("seed", HL_OPTION(o.seed),
            {.help = "RANSAC sampling and FLANN index seed", .source = kOurs, .label = "Seed"}, 0,
            std::numeric_limits<int>::max())
      .applies = [](const MatchOptions& o) { return o.geometric == "epipolar" || o.matcher == "flann"; };
  return t;
}

}  // namespace

const OptionTable<ExtractorOptions>& extractorOptionTable() {
  static const OptionTable<ExtractorOptions> t = makeExtractorTable();
  return t;
}

const OptionTable<MatchOptions>& matchOptionTable() {
  static const OptionTable<MatchOptions> t = makeMatchTable();
  return t;
}

}  // namespace hl
