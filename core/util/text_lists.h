#pragma once
// Small texts that option values are written as: comma-separated items, number lists and
// WxH sizes. Errors are std::invalid_argument saying what is wrong (the caller names the field).
//
//   std::vector<std::string> m = hl::parseItemList("alv, grad-nw");   // {"alv", "grad-nw"}
//   std::vector<double> k = hl::parseNumberList("500,501,320,240", 4, 4, "FX,FY,CX,CY in px");
//   auto [w, h] = hl::parseSizeText("160x120", 16, 4096);

#include <string>
#include <utility>
#include <vector>

namespace hl {

// "a, b,c" -> {"a", "b", "c"} (spaces trimmed; an empty text gives none); an empty item throws.
std::vector<std::string> parseItemList(const std::string& text);
std::string joinItemList(const std::vector<std::string>& items);  // "a,b,c"

// Between min_count and max_count numbers separated by commas; `what` names the expected form.
std::vector<double> parseNumberList(const std::string& text, size_t min_count, size_t max_count,
                                    const std::string& what);

// "WxH" with both in [min, max].
std::pair<int, int> parseSizeText(const std::string& text, int min, int max);

}  // namespace hl
