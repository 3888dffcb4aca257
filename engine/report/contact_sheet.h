// Contact sheets: many small pictures with captions on one page.
#pragma once

#include <string>
#include <vector>

#include "engine/report/image.h"

namespace fclass {

struct ContactSheetItem {
  RgbImage picture;
  std::string caption;  ///< may hold several lines ('\n'); cut to the cell width
};

/// Lays `items` out in rows of `columns` cells under a one-line `title`. Every cell is as
/// wide as the widest picture and as tall as the tallest plus the caption lines; the
/// pictures are centred in their cells. Text is white on a dark grey background.
RgbImage contactSheet(const std::vector<ContactSheetItem>& items, int columns,
                      const std::string& title);

}  // namespace fclass
