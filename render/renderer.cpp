#include "render/renderer.hpp"


#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "render/gl_api.hpp"
#include "render/text.hpp"

namespace hw {
namespace {

struct P {
  double x, y;
};

double wrap_into(double v, double l) {
  double r = std::fmod(v, l);
  if (r < 0) r += l;
  return r;
}

/// Collects the triangles of one object in cell coordinates and emits them in pixel coordinates, repeated
/// at the opposite edge(s) when the object crosses an edge of a torus.
template <class Vertex>
class WorldBatch {
 public:
  WorldBatch(std::vector<Vertex>& out, const FrameLayout& l, bool wrap) : out_(out), l_(l), wrap_(wrap) {}
  void tri(P a, P b, P c, Rgba col) {
    pts_.push_back(a);
    pts_.push_back(b);
    pts_.push_back(c);
    cols_.push_back(col);
  }
  void quad(P a, P b, P c, P d, Rgba col) {
    tri(a, b, c, col);
    tri(a, c, d, col);
  }
  void rect(double x0, double y0, double x1, double y1, Rgba col) { quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, col); }
  void end() {
    if (pts_.empty()) return;
    const double W = l_.grid_w, H = l_.grid_h;
    std::array<double, 3> sx{0, 0, 0}, sy{0, 0, 0};
    int nx = 1, ny = 1;
    if (wrap_) {
      double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
      for (const P& p : pts_) {
        minx = std::min(minx, p.x);
        maxx = std::max(maxx, p.x);
        miny = std::min(miny, p.y);
        maxy = std::max(maxy, p.y);
      }
      if (minx < 0) sx[nx++] = W;
      if (maxx > W) sx[nx++] = -W;
      if (miny < 0) sy[ny++] = H;
      if (maxy > H) sy[ny++] = -H;
    }
    for (int a = 0; a < nx; ++a)
      for (int b = 0; b < ny; ++b)
        for (std::size_t k = 0; k < pts_.size(); ++k) {
          const Rgba c = cols_[k / 3];
          out_.push_back({static_cast<float>(l_.px(pts_[k].x + sx[a])), static_cast<float>(l_.py(pts_[k].y + sy[b])),
                          c.r, c.g, c.b, c.a});
        }
    pts_.clear();
    cols_.clear();
  }

 private:
  std::vector<Vertex>& out_;
  const FrameLayout& l_;
  bool wrap_;
  std::vector<P> pts_;
  std::vector<Rgba> cols_;
};

/// Splits segment a->b at every cell edge and cell centre line (multiples of 1/2) it crosses; calls f(p, q) for
/// each piece.
template <class F>
void for_each_piece(P a, P b, F&& f) {
  double ts[128];
  int n = 0;
  ts[n++] = 0.0;
  auto crossings = [&](double u0, double u1) {
    if (u0 == u1) return;
    const double lo = std::min(u0, u1), hi = std::max(u0, u1);
    for (double k = std::floor(2 * lo) / 2 + 0.5; k < hi && n < 126; k += 0.5) ts[n++] = (k - u0) / (u1 - u0);
  };
  crossings(a.x, b.x);
  crossings(a.y, b.y);
  ts[n++] = 1.0;
  std::sort(ts, ts + n);
  for (int k = 0; k + 1 < n; ++k) {
    if (ts[k + 1] - ts[k] < 1e-9) continue;
    f(P{a.x + (b.x - a.x) * ts[k], a.y + (b.y - a.y) * ts[k]},
      P{a.x + (b.x - a.x) * ts[k + 1], a.y + (b.y - a.y) * ts[k + 1]});
  }
}

/// Dense cell index of the cell containing point p (wrapped on a torus), or -1 outside a bounded grid.
int cell_of(P p, int W, int H, bool wrap) {
  double x = p.x, y = p.y;
  if (wrap) {
    x = wrap_into(x, W);
    y = wrap_into(y, H);
  }
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  if (i < 0 || j < 0 || i >= W || j >= H) return -1;
  return j * W + i;
}

}  // namespace

Renderer::Renderer(int width, int height) : width_(width), height_(height), ctx_(width, height) {
  if (width <= 0 || height <= 0) throw std::runtime_error("renderer: size must be positive");
  image_.width = width;
  image_.height = height;
  image_.rgba.assign(static_cast<std::size_t>(width) * height * 4, 0);  // GL renders straight into this buffer
}

Renderer::~Renderer() = default;

FrameLayout Renderer::layout(const SceneView& view) const {
  return frame_layout(width_, height_, view.width, view.height);
}

void Renderer::build(const SceneView& view, const FrameLayout& l) {
  world_.clear();
  overlay_.clear();
  const int W = std::max(1, view.width), H = std::max(1, view.height), M = W * H;
  const double px1 = 1.0 / l.cell;  // one pixel, cells
  WorldBatch<Vertex> wb(world_, l, view.wrap);

  // Grid background, blocked cells, extra fills.
  if (view.blocked.size() == static_cast<std::size_t>(M))
    for (int c = 0; c < M; ++c)
      if (view.blocked[c]) wb.rect(c % W, c / W, c % W + 1, c / W + 1, kBlocked);
  for (const SceneCellFill& f : view.fills) wb.rect(f.i, f.j, f.i + 1, f.j + 1, f.color);
  wb.end();

  // Grid lines (not wrapped: the seam lines are drawn once at each edge).
  const double gw = std::max(px1, 0.03);
  WorldBatch<Vertex> plain(world_, l, false);
  for (int k = 0; k <= W; ++k) plain.rect(k - gw / 2, 0, k + gw / 2, H, kGridLine);
  for (int k = 0; k <= H; ++k) plain.rect(0, k - gw / 2, W, k + gw / 2, kGridLine);
  plain.end();

  // Trajectories (width 0): drawn as a traffic network, per cell and not per path. Every piece of a path inside
  // a cell is one of the cell's four half-edges (centre -> edge); a cell's count is the number of paths through
  // it, and each used half-edge is drawn once with a width proportional to that count.
  counts_.assign(M, 0);
  stamp_.assign(M, -1);
  halfedges_.assign(M, 0);
  for (std::size_t p = 0; p < view.paths.size(); ++p) {
    const ScenePolyline& pl = view.paths[p];
    if (pl.width > 0) continue;
    for (std::size_t k = 0; k + 1 < pl.points.size(); ++k)
      for_each_piece(P{pl.points[k].x, pl.points[k].y}, P{pl.points[k + 1].x, pl.points[k + 1].y}, [&](P a, P b) {
        const P m{(a.x + b.x) / 2, (a.y + b.y) / 2};
        const int c = cell_of(m, W, H, view.wrap);
        if (c < 0) return;
        if (stamp_[c] != static_cast<int>(p)) {
          stamp_[c] = static_cast<int>(p);
          ++counts_[c];
        }
        const double dx = m.x - (std::floor(m.x) + 0.5), dy = m.y - (std::floor(m.y) + 0.5);
        const int bit = std::fabs(dx) >= std::fabs(dy) ? (dx >= 0 ? 1 : 2) : (dy >= 0 ? 4 : 8);  // E W N S
        halfedges_[c] |= static_cast<std::uint8_t>(bit);
      });
  }
  {
    // Widths in whole pixels (at least 1.5 px); runs of cells joined along a row (column) with one width become
    // one rectangle, so a lane costs two triangles, not two per cell.
    widths_.assign(M, 0.0);
    for (int c = 0; c < M; ++c)
      if (halfedges_[c]) {
        const double w = std::clamp(kWidthPerTrajectory * counts_[c], 0.0, kMaxTrajectoryWidth) * l.cell;
        widths_[c] = std::max(1.5, std::round(w)) / l.cell;
      }
    WorldBatch<Vertex> net(world_, l, false);
    for (int pass = 0; pass < 2; ++pass) {  // 0: horizontal spans (E/W), 1: vertical spans (N/S)
      const int lines = pass == 0 ? H : W, along = pass == 0 ? W : H;
      const std::uint8_t lo_bit = pass == 0 ? 2 : 8, hi_bit = pass == 0 ? 1 : 4;
      for (int a = 0; a < lines; ++a) {
        bool open = false;
        double start = 0, end = 0, width = 0;
        auto flush = [&] {
          if (!open) return;
          const double h = width / 2, mid = a + 0.5;
          if (pass == 0)
            net.rect(start, mid - h, end, mid + h, kTrajectory);
          else
            net.rect(mid - h, start, mid + h, end, kTrajectory);
          open = false;
        };
        for (int k = 0; k < along; ++k) {
          const int c = pass == 0 ? a * W + k : k * W + a;
          const std::uint8_t e = halfedges_[c];
          if (!(e & (lo_bit | hi_bit))) {
            flush();
            continue;
          }
          const double h = widths_[c] / 2, centre = k + 0.5;
          const double s0 = (e & lo_bit) ? k : centre - h, s1 = (e & hi_bit) ? k + 1.0 : centre + h;
          if (open && end == k && s0 == k && width == widths_[c]) {
            end = s1;  // continues the run
          } else {
            flush();
            open = true;
            start = s0;
            end = s1;
            width = widths_[c];
          }
          if (!(e & hi_bit)) flush();
        }
        flush();
      }
    }
    net.end();
  }
  // Width > 0 polylines (e.g. map arrows) are drawn one by one; every polyline gets its arrowhead.
  for (const ScenePolyline& pl : view.paths) {
    if (pl.points.size() < 2) continue;
    double last_w = 0;
    P last_dir{0, 0};
    for (std::size_t k = 0; k + 1 < pl.points.size(); ++k) {
      for_each_piece(P{pl.points[k].x, pl.points[k].y}, P{pl.points[k + 1].x, pl.points[k + 1].y}, [&](P a, P b) {
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const P d{(b.x - a.x) / len, (b.y - a.y) / len};
        last_dir = d;
        if (pl.width <= 0) {
          const int c = cell_of(P{(a.x + b.x) / 2, (a.y + b.y) / 2}, W, H, view.wrap);
          last_w = std::clamp(kWidthPerTrajectory * (c >= 0 ? counts_[c] : 1), 1.5 * px1, kMaxTrajectoryWidth);
          return;
        }
        const P n{-d.y, d.x};
        const double h = pl.width / 2;
        const P a0{a.x - d.x * h, a.y - d.y * h}, b0{b.x + d.x * h, b.y + d.y * h};
        wb.quad({a0.x + n.x * h, a0.y + n.y * h}, {b0.x + n.x * h, b0.y + n.y * h}, {b0.x - n.x * h, b0.y - n.y * h},
                {a0.x - n.x * h, a0.y - n.y * h}, pl.color);
        wb.end();
        last_w = pl.width;
      });
    }
    if (pl.arrow && last_w > 0) {
      const P e{pl.points.back().x, pl.points.back().y};
      const double s = std::clamp(2.5 * last_w, 0.3, 0.8);
      const P d = last_dir, n{-d.y, d.x};
      const P tip{e.x + d.x * s * 0.5, e.y + d.y * s * 0.5};
      const P base{e.x - d.x * s * 0.5, e.y - d.y * s * 0.5};
      wb.tri(tip, {base.x + n.x * s * 0.5, base.y + n.y * s * 0.5}, {base.x - n.x * s * 0.5, base.y - n.y * s * 0.5},
             pl.color);
      wb.end();
    }
  }

  // Reserved cells, blended over the trajectories (the only translucent pass); then opaque targets and vehicles.
  split_ = world_.size();
  if (view.reserved.size() == static_cast<std::size_t>(M))
    for (int c = 0; c < M; ++c)
      if (view.reserved[c]) wb.rect(c % W, c / W, c % W + 1, c / W + 1, kReserved);
  wb.end();
  split2_ = world_.size();

  // Targets: square outlines larger than a vehicle.
  const double half = 0.46, t = 0.08;
  for (const SceneTarget& tg : view.targets) {
    const double cx = tg.i + 0.5, cy = tg.j + 0.5;
    wb.rect(cx - half, cy - half, cx + half, cy - half + t, tg.color);
    wb.rect(cx - half, cy + half - t, cx + half, cy + half, tg.color);
    wb.rect(cx - half, cy - half + t, cx - half + t, cy + half - t, tg.color);
    wb.rect(cx + half - t, cy - half + t, cx + half, cy + half - t, tg.color);
    wb.end();
  }

  // Vehicles: dark outline, body, and a dark bar across the front end.
  for (const SceneVehicle& v : view.vehicles) {
    const P u{std::cos(v.theta), std::sin(v.theta)}, n{-u.y, u.x};
    auto box = [&](double a0, double a1, double hw, Rgba col) {  // along-axis span [a0, a1], half-width hw
      auto at = [&](double a, double c) { return P{v.x + u.x * a + n.x * c, v.y + u.y * a + n.y * c}; };
      wb.quad(at(a0, -hw), at(a1, -hw), at(a1, hw), at(a0, hw), col);
    };
    const double hl = v.length / 2, hwid = v.width / 2, e = std::max(px1, 0.04);
    const Rgba dark{30, 30, 30, 255};
    if (v.violating) {
      const double r = std::max(3 * e, 0.1);  // a thick red outline around the dark one, cells
      box(-hl - r, hl + r, hwid + r, kViolating);
    }
    box(-hl - e, hl + e, hwid + e, dark);
    box(-hl, hl, hwid, v.color);
    const double f0 = hl * 0.55, f1 = hl * 0.9;
    if (v.front >= 0)
      box(f0, f1, hwid * 0.75, dark);
    else
      box(-f1, -f0, hwid * 0.75, dark);
    wb.end();
  }

  // Text overlay in the band above the grid.
  if (!view.overlay.empty()) {
    float maxw = 1;
    for (const std::string& s : view.overlay) maxw = std::max(maxw, text_width(s));
    const double lines = static_cast<double>(view.overlay.size());
    const double margin = l.x0;
    const double scale = std::max(0.5, std::min(l.band * 0.92 / (lines * kTextLineHeight), (width_ - 2 * margin) / maxw));
    const double top = std::max(0.0, (l.band - lines * kTextLineHeight * scale) / 2) + 2 * scale;
    for (std::size_t k = 0; k < view.overlay.size(); ++k) {
      const double ox = margin, oy = top + k * kTextLineHeight * scale;
      for (const GlyphQuad& g : text_quads(view.overlay[k])) {
        const float x0 = static_cast<float>(ox + g.x0 * scale), x1 = static_cast<float>(ox + g.x1 * scale);
        const float y0 = static_cast<float>(oy + g.y0 * scale), y1 = static_cast<float>(oy + g.y1 * scale);
        const Rgba c = kText;
        overlay_.push_back({x0, y0, c.r, c.g, c.b, c.a});
        overlay_.push_back({x1, y0, c.r, c.g, c.b, c.a});
        overlay_.push_back({x1, y1, c.r, c.g, c.b, c.a});
        overlay_.push_back({x0, y0, c.r, c.g, c.b, c.a});
        overlay_.push_back({x1, y1, c.r, c.g, c.b, c.a});
        overlay_.push_back({x0, y1, c.r, c.g, c.b, c.a});
      }
    }
  }
}

void Renderer::flush(const std::vector<Vertex>& v, std::size_t first, std::size_t last) {
  if (last <= first) return;
  const GlApi& gl = gl_api();
  gl.VertexPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].x);
  gl.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v[0].r);
  gl.DrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(last - first));
}

const Image& Renderer::draw(const SceneView& view) {
  const FrameLayout l = layout(view);
  build(view, l);
  ctx_.make_current(image_.rgba.data());
  const GlApi& gl = gl_api();
  gl.Viewport(0, 0, width_, height_);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0, width_, height_, 0, -1, 1);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Disable(GL_DEPTH_TEST);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.ClearColor(kBackground.r / 255.f, kBackground.g / 255.f, kBackground.b / 255.f, 1.f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  // Clip world geometry (and its wrapped copies) to the grid square; GL window y grows upwards.
  const int sw = static_cast<int>(std::lround(l.cell * l.grid_w)), sh = static_cast<int>(std::lround(l.cell * l.grid_h));
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(static_cast<GLint>(l.x0), static_cast<GLint>(height_ - (l.y0 + sh)), sw, sh);
  gl.Disable(GL_BLEND);
  flush(world_, 0, split_);
  gl.Enable(GL_BLEND);
  flush(world_, split_, split2_);
  gl.Disable(GL_BLEND);
  flush(world_, split2_, world_.size());
  gl.Disable(GL_SCISSOR_TEST);
  flush(overlay_, 0, overlay_.size());
  gl.Finish();
  return image_;
}

}  // namespace hw
