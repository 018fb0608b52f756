#include "render/overlay_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>

#include "render/gl_api.hpp"
#include "render/gl_bindings.hpp"

namespace crater {

int overlayFontSize(int image_height) {
  return std::max(9, static_cast<int>(std::lround(image_height / 45.0)));
}

std::vector<double> niceTicks(double low, double high, int count) {
  std::vector<double> ticks;
  if (!(high > low) || count < 1) return ticks;
  const double raw = (high - low) / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * decade;
    if (step >= raw) break;
  }
  // Tick k at k * step: multiplying (not accumulating) keeps 0.3 from coming out 0.30000004.
  for (double k = std::ceil(low / step - 1e-9); k * step <= high + 1e-9 * step; k += 1.0) {
    ticks.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);
  }
  return ticks;
}

std::string formatTick(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

OverlayPass::OverlayPass(const std::string& font_path, int font_size)
    : atlas_(font_path, font_size) {
  gl::GenVertexArrays(1, &vao_);
  gl::GenBuffers(1, &vertices_);
  gl::GenTextures(1, &texture_);
  gl::BindVertexArray(vao_);
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  gl::EnableVertexAttribArray(binding::kAttrPosition);
  gl::VertexAttribPointer(binding::kAttrPosition, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, position)));
  gl::EnableVertexAttribArray(binding::kAttrTexel);
  gl::VertexAttribPointer(binding::kAttrTexel, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, texel)));
  gl::EnableVertexAttribArray(binding::kAttrColour);
  gl::VertexAttribPointer(binding::kAttrColour, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, colour)));
  gl::BindVertexArray(0);

  gl::ActiveTexture(GL_TEXTURE0 + binding::kGlyphAtlasUnit);
  gl::BindTexture(GL_TEXTURE_2D, texture_);
  gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl::TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_.width(), atlas_.height(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, atlas_.coverage().data());
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

OverlayPass::~OverlayPass() {
  gl::DeleteTextures(1, &texture_);
  gl::DeleteBuffers(1, &vertices_);
  gl::DeleteVertexArrays(1, &vao_);
}

void OverlayPass::addRect(double x0, double y0, double x1, double y1, Rgba c) {
  const float a = static_cast<float>(x0), b = static_cast<float>(y0);
  const float p = static_cast<float>(x1), q = static_cast<float>(y1);
  const Vertex v[6] = {{{a, b}, {-1, -1}, {c[0], c[1], c[2], c[3]}},
                       {{p, b}, {-1, -1}, {c[0], c[1], c[2], c[3]}},
                       {{p, q}, {-1, -1}, {c[0], c[1], c[2], c[3]}},
                       {{a, b}, {-1, -1}, {c[0], c[1], c[2], c[3]}},
                       {{p, q}, {-1, -1}, {c[0], c[1], c[2], c[3]}},
                       {{a, q}, {-1, -1}, {c[0], c[1], c[2], c[3]}}};
  batch_.insert(batch_.end(), v, v + 6);
}

void OverlayPass::addText(double x, double baseline, const std::string& text, Rgba c) {
  double pen = std::round(x);
  const double base = std::round(baseline);
  for (char ch : text) {
    const Glyph& g = atlas_.glyph(ch);
    if (g.width > 0 && g.height > 0) {
      const float x0 = static_cast<float>(pen + g.bearing_x);
      const float y0 = static_cast<float>(base - g.bearing_y);
      const float x1 = x0 + static_cast<float>(g.width), y1 = y0 + static_cast<float>(g.height);
      const float u0 = static_cast<float>(g.x), v0 = static_cast<float>(g.y);
      const float u1 = u0 + static_cast<float>(g.width), v1 = v0 + static_cast<float>(g.height);
      const Vertex v[6] = {{{x0, y0}, {u0, v0}, {c[0], c[1], c[2], c[3]}},
                           {{x1, y0}, {u1, v0}, {c[0], c[1], c[2], c[3]}},
                           {{x1, y1}, {u1, v1}, {c[0], c[1], c[2], c[3]}},
                           {{x0, y0}, {u0, v0}, {c[0], c[1], c[2], c[3]}},
                           {{x1, y1}, {u1, v1}, {c[0], c[1], c[2], c[3]}},
                           {{x0, y1}, {u0, v1}, {c[0], c[1], c[2], c[3]}}};
      batch_.insert(batch_.end(), v, v + 6);
    }
    pen += g.advance;
  }
}

int colourBarStripWidth(const TextAtlas& atlas, const OverlayContent& content) {
  const int f = atlas.lineHeight();
  int widest = 0;
  for (double t : scaleTicks(content.scale, content.range.first, content.range.second)) {
    widest = std::max(widest, atlas.textWidth(formatTick(t)));
  }
  const int pad = std::max(2, f / 2);
  const int bar = std::max(4, f * 2 / 3);
  return pad + bar + pad / 2 + pad / 2 + widest + pad;
}

void OverlayPass::addTimeStamp(const View&, const OverlayDef& parts, const OverlayContent& content,
                               Rgba ink, Rgba box) {
  char stamp[64];
  std::snprintf(stamp, sizeof stamp, "t = %.3f ms", content.time * 1.0e3);
  const std::string text = parts.time_prefix + stamp;
  const double pad = std::max(2, atlas_.lineHeight() / 2);
  const double w = atlas_.textWidth(text);
  addRect(pad / 2, pad / 2, pad * 1.5 + w, pad * 1.5 + atlas_.lineHeight(), box);
  addText(pad, pad + atlas_.ascender(), text, ink);
  time_right_ = pad * 1.5 + w;
}

void OverlayPass::addScaleBar(const View& view, Rgba ink, Rgba box) {
  // The largest 1, 2 or 5 x 10^k m within a fifth of the visible box (or view).
  const double visible = (view.content_right - view.content_left) / view.pixels_per_metre;
  const double target = 0.2 * (visible > 0.0 ? visible : view.worldWidth());
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  double length = decade;
  for (double m : {2.0, 5.0}) {
    if (m * decade <= target) length = m * decade;
  }
  const std::string label = formatTick(length * 1.0e3) + " mm";
  const double pad = std::max(2, atlas_.lineHeight() / 2);
  const double bar_px = length * view.pixels_per_metre;
  const double thickness = std::max(2.0, std::round(atlas_.lineHeight() / 6.0));
  const double label_w = atlas_.textWidth(label);
  const double box_w = std::max(bar_px, label_w);
  // Beside the box's bottom-left corner where there is room, else the view's bottom left.
  double x0 = view.viewport_x + pad, bottom = view.image_height - pad;
  if (view.content_left - view.viewport_x >= box_w + 3 * pad) {
    x0 = view.content_left - 2 * pad - box_w;
    bottom = std::min(bottom, view.content_bottom);
  }
  addRect(x0 - pad / 2, bottom - thickness - pad / 2 - atlas_.lineHeight() - pad / 2,
          x0 + box_w + pad / 2, bottom + pad / 2, box);
  addRect(x0, bottom - thickness, x0 + bar_px, bottom, ink);
  addText(x0 + std::max(0.0, (bar_px - label_w) / 2),
          bottom - thickness - pad / 2 - (atlas_.lineHeight() - atlas_.ascender()), label, ink);
}

void OverlayPass::addColourBar(const View& view, const OverlayContent& content, bool titled, Rgba ink,
                               Rgba box) {
  if (content.colormap == nullptr) return;
  const int f = atlas_.lineHeight();
  const double pad = std::max(2, f / 2);
  const double bar_w = std::max(4, f * 2 / 3);
  // Next to the box where the strip has room to move in, else at the image's right edge.
  const double strip_x = std::min<double>(view.image_width - colourBarStripWidth(content),
                                          view.content_right + 2 * pad);
  const double x0 = strip_x + pad, x1 = x0 + bar_w;
  // A title wider than the picture (a sheet's narrow panel) goes on two lines, split after
  // its last ", " or "; " that leaves a first line which fits.
  std::vector<std::string> lines;
  if (titled) lines.push_back(content.colour_label);
  const double room = view.image_width - 2 * pad;
  if (titled && atlas_.textWidth(content.colour_label) > room) {
    for (std::size_t cut = content.colour_label.size(); cut-- > 1;) {
      const char c = content.colour_label[cut - 1];
      if ((c == ',' || c == ';') && content.colour_label[cut] == ' ' &&
          atlas_.textWidth(content.colour_label.substr(0, cut)) <= room) {
        lines = {content.colour_label.substr(0, cut), content.colour_label.substr(cut + 1)};
        break;
      }
    }
  }
  double title_w = 0;
  for (const std::string& line : lines) title_w = std::max<double>(title_w, atlas_.textWidth(line));
  const double title_h = f * static_cast<double>(lines.size());
  // The title starts over the bar and runs right, or ends at the image's edge.
  const double title_x = std::max(pad, std::min(x0, view.image_width - pad - title_w));
  // The title shares the top line with the time stamp when both fit, else goes below it.
  // Untitled, the bar starts a line down (its top tick's label clears the image's edge).
  const double title_top = titled && title_x < time_right_ + pad ? pad + f : 0.0;
  const double top = titled ? title_top + pad * 2.5 + title_h : pad * 1.5 + f / 2.0;
  const double bottom = view.image_height - pad * 2 - f;
  legend_top_ = title_top > 0.0 ? title_top + pad + title_h : pad * 1.5 + (titled ? title_h : f);
  if (bottom - top < 16) return;
  const double height = bottom - top;
  if (titled) {
    addRect(title_x - pad / 2, title_top + pad / 2, title_x + title_w + pad / 2,
            title_top + pad * 1.5 + title_h, box);
  }
  for (std::size_t k = 0; k < lines.size(); ++k) {
    addText(title_x, title_top + pad + atlas_.ascender() + f * static_cast<double>(k), lines[k],
            ink);
  }
  addRect(x0 - 1, top - 1, x1 + 1, bottom + 1, ink);
  for (int k = 0; k < Colormap::kEntries; ++k) {
    const Rgb8 c = content.colormap->entry(k);
    addRect(x0, bottom - height * (k + 1) / Colormap::kEntries, x1,
            bottom - height * k / Colormap::kEntries, {c[0], c[1], c[2], 255});
  }
  const auto [low, high] = content.range;
  for (double t : scaleTicks(content.scale, low, high)) {
    const double y = std::round(bottom - scaleFraction(content.scale, t, low, high) * height);
    addRect(x1, y - 0.5, x1 + pad / 2, y + 0.5, ink);
    addText(x1 + pad, y + atlas_.ascender() * 0.36, formatTick(t), ink);
  }
}

void OverlayPass::addChainLegend(const View&, const OverlayContent& content, Rgba ink, Rgba box) {
  // Under the time stamp: the sky above a bed is where the picture is emptiest.
  const std::string text = "chains: width ~ |Fn|, max " + formatTick(content.chain_force) + " N";
  const double pad = std::max(2, atlas_.lineHeight() / 2);
  const double top = legend_top_;
  const double w = atlas_.textWidth(text);
  addRect(pad / 2, top, pad * 1.5 + w, top + pad + atlas_.lineHeight(), box);
  addText(pad, top + pad / 2 + atlas_.ascender(), text, ink);
}

void OverlayPass::draw(const View& view, const OverlayDef& parts, const OverlayContent& content,
                       std::array<std::uint8_t, 3> background) {
  // Dark ink on a light background and the reverse (Rec. 709 luma).
  const double luma = 0.2126 * background[0] + 0.7152 * background[1] + 0.0722 * background[2];
  const Rgba ink = luma > 128 ? Rgba{25, 25, 28, 255} : Rgba{235, 235, 235, 255};
  const Rgba box = {background[0], background[1], background[2], 200};
  batch_.clear();
  time_right_ = 0.0;
  if (parts.time) addTimeStamp(view, parts, content, ink, box);
  if (parts.scale_bar) addScaleBar(view, ink, box);
  if (parts.colour_bar) addColourBar(view, content, parts.colour_bar_title, ink, box);
  if (parts.colour_bar && content.chain_force > 0.0) addChainLegend(view, content, ink, box);
  if (batch_.empty()) return;
  program_.use();
  gl::ActiveTexture(GL_TEXTURE0 + binding::kGlyphAtlasUnit);
  gl::BindTexture(GL_TEXTURE_2D, texture_);
  gl::BindVertexArray(vao_);
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(batch_.size() * sizeof(Vertex)),
                 batch_.data(), GL_STREAM_DRAW);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(batch_.size()));
  gl::BindVertexArray(0);
}

}  // namespace crater
