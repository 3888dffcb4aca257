#include "engine/report/contact_sheet.h"

#include <algorithm>
#include <sstream>

namespace fclass {

namespace {

std::vector<std::string> lines(const std::string& text, size_t max_chars) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() > max_chars) line = line.substr(0, max_chars > 1 ? max_chars - 1 : 0) + "~";
    out.push_back(line);
  }
  return out;
}

}  // namespace

RgbImage contactSheet(const std::vector<ContactSheetItem>& items, int columns,
                      const std::string& title) {
  const Rgb background{40, 40, 40}, text{235, 235, 235};
  const int pad = 6, line_h = 9, title_h = 20;
  columns = std::max(1, columns);
  int pic_w = 1, pic_h = 1;
  size_t caption_lines = 1;
  for (const auto& item : items) {
    pic_w = std::max(pic_w, item.picture.width);
    pic_h = std::max(pic_h, item.picture.height);
    caption_lines = std::max(caption_lines, lines(item.caption, 1000).size());
  }
  const int cell_w = pic_w + pad, cell_h = pic_h + pad + static_cast<int>(caption_lines) * line_h;
  const int rows = (static_cast<int>(items.size()) + columns - 1) / columns;
  const int width = std::max(pad + columns * cell_w, textWidth(title) + 2 * pad);
  RgbImage sheet(width, title_h + std::max(1, rows) * cell_h + pad, background);
  sheet.drawText(pad, 6, title, text);
  const size_t max_chars = static_cast<size_t>(std::max(1, (cell_w - 2) / 6));
  for (size_t i = 0; i < items.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    const int x = pad + col * cell_w, y = title_h + row * cell_h;
    const RgbImage& pic = items[i].picture;
    sheet.blit(pic, x + (pic_w - pic.width) / 2, y + (pic_h - pic.height) / 2);
    const auto caption = lines(items[i].caption, max_chars);
    for (size_t k = 0; k < caption.size(); ++k) {
      sheet.drawText(x, y + pic_h + 3 + static_cast<int>(k) * line_h, caption[k], text);
    }
  }
  return sheet;
}

}  // namespace fclass
