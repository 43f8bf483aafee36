// The dashboard (docs/drive.md).
#include "window/dashboard.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace iwdsim::window {

namespace {

constexpr float kPi = 3.14159265f;
ImU32 rgba(int r, int g, int b, int a = 255) {
  return IM_COL32(r, g, b, a);
}
const ImU32 kPanel = rgba(12, 14, 18, 190), kText = rgba(235, 235, 230), kDim = rgba(150, 155, 160),
            kGreen = rgba(90, 200, 110), kAmber = rgba(240, 180, 40), kRed = rgba(230, 60, 50),
            kBlue = rgba(80, 150, 240);

void text(ImDrawList* dl, float x, float y, ImU32 c, const std::string& s, float size = 0) {
  if (size > 0)
    dl->AddText(ImGui::GetFont(), size, {x, y}, c, s.c_str());
  else
    dl->AddText({x, y}, c, s.c_str());
}

void text_centred(ImDrawList* dl, float x, float y, ImU32 c, const std::string& s, float size) {
  const ImVec2 sz = ImGui::GetFont()->CalcTextSizeA(size, 1e9f, 0.0f, s.c_str());
  dl->AddText(ImGui::GetFont(), size, {x - sz.x / 2, y - sz.y / 2}, c, s.c_str());
}

// A vertical bar from 0 (bottom) to 1 (top), with a value that may be negative (drawn downward
// from the middle when `signed_bar`).
void bar(ImDrawList* dl, float x, float y, float w, float h, double value, bool signed_bar,
         ImU32 col) {
  dl->AddRectFilled({x, y}, {x + w, y + h}, rgba(40, 44, 50, 220));
  const float v = static_cast<float>(std::clamp(value, signed_bar ? -1.0 : 0.0, 1.0));
  if (signed_bar) {
    const float mid = y + h / 2;
    if (v >= 0)
      dl->AddRectFilled({x, mid - v * h / 2}, {x + w, mid}, col);
    else
      dl->AddRectFilled({x, mid}, {x + w, mid - v * h / 2}, col);
    dl->AddLine({x - 1, mid}, {x + w + 1, mid}, kDim);
  } else {
    dl->AddRectFilled({x, y + h * (1 - v)}, {x + w, y + h}, col);
  }
  dl->AddRect({x, y}, {x + w, y + h}, kDim);
}

}  // namespace

float DialGeometry::angle_of(double kmh, double max_kmh) const {
  // 240° sweep from bottom left (225°) clockwise to bottom right (−15°).
  const double f = std::clamp(kmh / max_kmh, 0.0, 1.0);
  return static_cast<float>((225.0 - 240.0 * f) * kPi / 180.0);
}

namespace {

// The instruments are laid out for a window at least this large [px]; a smaller one shows the
// same layout scaled down, so that no panel falls off the edge.
constexpr float kLayoutWidth = 1180.0f, kLayoutHeight = 600.0f;

float layout_scale(int width, int height) {
  return std::min(
      {1.0f, static_cast<float>(width) / kLayoutWidth, static_cast<float>(height) / kLayoutHeight});
}

// The dial in layout pixels of a layout W × H.
DialGeometry dial_in_layout(float W, float H) {
  const float r = std::clamp(0.11f * std::min(W, H * 16.0f / 9.0f), 55.0f, 120.0f);
  return {W * 0.5f, H - r - 18.0f, r};
}

void draw_layout(ImDrawList* dl, const DashboardData& d, float W, float H);

}  // namespace

DialGeometry speed_dial_geometry(int width, int height) {
  const float s = layout_scale(width, height);
  const DialGeometry g =
      dial_in_layout(static_cast<float>(width) / s, static_cast<float>(height) / s);
  return {g.cx * s, g.cy * s, g.radius * s};
}

void draw_dashboard(const DashboardData& d, int width, int height) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float s = layout_scale(width, height);
  const float W = static_cast<float>(width) / s, H = static_cast<float>(height) / s;
  // Drawn at layout size, then every vertex (and the clip rectangle) scaled onto the window.
  const int vtx0 = dl->VtxBuffer.Size, cmd0 = dl->CmdBuffer.Size;
  dl->PushClipRect({0, 0}, {W, H}, false);
  draw_layout(dl, d, W, H);
  dl->PopClipRect();
  if (s < 1.0f) {
    for (int i = vtx0; i < dl->VtxBuffer.Size; ++i) {
      dl->VtxBuffer[i].pos.x *= s;
      dl->VtxBuffer[i].pos.y *= s;
    }
    for (int i = std::max(cmd0 - 1, 0); i < dl->CmdBuffer.Size; ++i) {
      ImVec4& c = dl->CmdBuffer[i].ClipRect;
      if (c.z > static_cast<float>(width) + 0.5f || c.w > static_cast<float>(height) + 0.5f)
        c = ImVec4(c.x * s, c.y * s, c.z * s, c.w * s);
    }
  }
}

namespace {

// Speed dial with the running average as a second, hollow marker.
void draw_speed_dial(ImDrawList* dl, const DashboardData& d, const DialGeometry& g, float fs) {
  const double speed_kmh = core::mps_to_kmh(d.live.speed_mps);
  const double average_kmh = core::mps_to_kmh(d.live.average_speed_mps);
  dl->AddCircleFilled({g.cx, g.cy}, g.radius + 8, kPanel, 48);
  for (int v = 0; v <= static_cast<int>(d.dial_max_kmh); v += 10) {
    const float a = g.angle_of(v, d.dial_max_kmh);
    const float r0 = g.radius * (v % 20 == 0 ? 0.82f : 0.9f);
    dl->AddLine({g.cx + r0 * std::cos(a), g.cy - r0 * std::sin(a)},
                {g.cx + g.radius * std::cos(a), g.cy - g.radius * std::sin(a)}, kText, 2.0f);
    if (v % 20 == 0)
      text_centred(dl, g.cx + 0.66f * g.radius * std::cos(a), g.cy - 0.66f * g.radius * std::sin(a),
                   kDim, fmt::format("{}", v), fs * 0.9f);
  }
  {
    const float a = g.angle_of(average_kmh, d.dial_max_kmh);
    const ImVec2 p{g.cx + 0.95f * g.radius * std::cos(a), g.cy - 0.95f * g.radius * std::sin(a)};
    dl->AddCircle(p, 6, kBlue, 12, 2.5f);
    const float n = g.angle_of(speed_kmh, d.dial_max_kmh);
    dl->AddLine({g.cx, g.cy},
                {g.cx + 0.92f * g.radius * std::cos(n), g.cy - 0.92f * g.radius * std::sin(n)},
                kRed, 4.0f);
    dl->AddCircleFilled({g.cx, g.cy}, 7, kRed, 16);
  }
  text_centred(dl, g.cx, g.cy + 0.38f * g.radius, kText, fmt::format("{:.0f}", speed_kmh),
               fs * 2.0f);
  text_centred(dl, g.cx, g.cy + 0.62f * g.radius, kDim, "km/h", fs);
  text_centred(dl, g.cx, g.cy - 0.35f * g.radius, kBlue, fmt::format("avg {:.1f}", average_kmh),
               fs);
}

// Left of the dial: distance, energy, pedals and steering.
void draw_left_panel(ImDrawList* dl, const DashboardData& d, const DialGeometry& g, float H,
                     float fs) {
  const sim::LiveFigures& f = d.live;
  const float lx = g.cx - g.radius - 250, ly = H - 170;
  dl->AddRectFilled({lx, ly}, {lx + 225, H - 12}, kPanel, 6);
  text(dl, lx + 10, ly + 8, kText, fmt::format("distance {:.2f} km", f.distance_m / 1e3));
  if (d.remaining_m >= 0) {
    text(dl, lx + 10, ly + 8 + fs * 1.3f, kDim,
         fmt::format("remaining {:.2f} km", d.remaining_m / 1e3));
    const float share =
        static_cast<float>(f.distance_m / std::max(f.distance_m + d.remaining_m, 1.0));
    dl->AddRectFilled({lx + 10, ly + 10 + fs * 2.6f}, {lx + 215, ly + 18 + fs * 2.6f},
                      rgba(40, 44, 50));
    dl->AddRectFilled({lx + 10, ly + 10 + fs * 2.6f}, {lx + 10 + 205 * share, ly + 18 + fs * 2.6f},
                      kBlue);
  } else {
    text(dl, lx + 10, ly + 8 + fs * 1.3f, kDim, "endless route");
  }
  text(dl, lx + 10, ly + 24 + fs * 3.0f, kText, fmt::format("{:.2f} kWh/km", f.energy_per_km_kwh));
  // Pedals and steering.
  const float py = ly + 30 + fs * 4.2f;
  bar(dl, lx + 10, py, 14, 60, std::max(f.motor_command, 0.0), false, kGreen);
  bar(dl, lx + 30, py, 14, 60, std::max(-f.motor_command, 0.0), false, kBlue);
  bar(dl, lx + 50, py, 14, 60, f.brake, false, kRed);
  text(dl, lx + 8, py + 62, kDim, "h+ h- brk");
  {
    const float cx = lx + 150, cy = py + 30, r = 28;
    dl->AddCircle({cx, cy}, r, kText, 32, 3.0f);
    const float a = static_cast<float>(f.steer_wheel_rad);
    dl->AddLine({cx, cy}, {cx - r * std::sin(a), cy - r * std::cos(a)}, kAmber, 3.0f);
    text(dl, cx - 40, cy + r + 2, kDim,
         fmt::format("{:+.0f}° {:+.0f} N·m", a * 180 / kPi, f.steering_torque_nm));
  }
}

// Coolant temperatures against their limit, in a panel from x = cx; bars of height mh.
void draw_coolant(ImDrawList* dl, const sim::LiveFigures& f, float cx, float H, float mh,
                  float fs) {
  const float cw = static_cast<float>(f.motor_outlet_c.size() + 3) * 14 + 30;
  dl->AddRectFilled({cx, H - 170}, {cx + cw, H - 12}, kPanel, 6);
  text(dl, cx + 6, H - 166, kDim, "coolant °C");
  const double lo = std::min(f.ambient_c, f.outlet_limit_c) - 5,
               hi = std::max(f.ambient_c, f.outlet_limit_c) + 15;
  const auto tbar = [&](float x, double t, ImU32 c) {
    bar(dl, x, H - 148, 10, mh, (t - lo) / (hi - lo), false, t > f.outlet_limit_c ? kRed : c);
  };
  float x = cx + 8;
  tbar(x, f.motor_inlet_c, kBlue);
  x += 14;
  double hottest = -1e9;
  for (double t : f.motor_outlet_c) {
    tbar(x, t, kAmber);
    x += 14;
    hottest = std::max(hottest, t);
  }
  tbar(x, f.radiator_inlet_c, kAmber);
  x += 14;
  tbar(x, f.radiator_c, kBlue);
  const float ylim = H - 148 + mh * static_cast<float>(1 - (f.outlet_limit_c - lo) / (hi - lo));
  dl->AddLine({cx + 4, ylim}, {x + 14, ylim}, kRed, 2.0f);
  text(dl, cx + 6, H - 50, kText, fmt::format("out {:.1f}", hottest));
  text(dl, cx + 6, H - 50 + fs * 1.1f, kDim, fmt::format("limit {:.0f}", f.outlet_limit_c));
}

// Right of the dial: motors (torque against the envelope at their speed), then the coolant.
void draw_right_panels(ImDrawList* dl, const DashboardData& d, const DialGeometry& g, float H,
                       float fs) {
  const sim::LiveFigures& f = d.live;
  const float rx = g.cx + g.radius + 25;
  const float n = static_cast<float>(std::max<std::size_t>(f.motors.size(), 1));
  const float bw = 18, gap = 8, pw = n * (bw + gap) + 20;
  const float mh = 90;
  dl->AddRectFilled({rx, H - 170}, {rx + pw, H - 12}, kPanel, 6);
  text(dl, rx + 8, H - 166, kDim, "motor torque / envelope");
  for (std::size_t i = 0; i < f.motors.size(); ++i) {
    const auto& m = f.motors[i];
    const float x = rx + 10 + static_cast<float>(i) * (bw + gap);
    const double share = m.torque_limit_nm > 0 ? m.torque_nm / m.torque_limit_nm : 0.0;
    bar(dl, x, H - 148, bw, mh, share, true, share >= 0 ? kGreen : kBlue);
    // Slip limiter active: the wheel gets less than the driver asked.
    const bool limited = std::fabs(m.motor_command) < std::fabs(f.motor_command) - 0.02;
    dl->AddCircleFilled({x + bw / 2, H - 48}, 5, limited ? kAmber : rgba(60, 60, 60), 10);
    // The friction under the wheel, coloured by μ.
    const int mu8 = static_cast<int>(std::clamp(m.mu, 0.0, 1.0) * 255);
    dl->AddRectFilled({x, H - 38}, {x + bw, H - 30}, rgba(255 - mu8, mu8, 60));
    text(dl, x, H - 28, kDim, m.wheel);
  }
  text(dl, rx + 8, H - 56 + 2 - fs * 0.2f, kDim, "");
  if (!f.motors.empty()) {
    double pk = 0, rpm = 0;
    for (const auto& m : f.motors) {
      pk = std::max(pk, std::fabs(m.power_kw));
      rpm = std::max(rpm, std::fabs(m.speed_rpm));
    }
    text(dl, rx + pw + 8 - pw, H - 166 + fs * 1.2f, kText,
         fmt::format("max {:.0f} kW  {:.0f} rpm", pk, rpm));
  }
  if (f.cooling) draw_coolant(dl, f, rx + pw + 10, H, mh, fs);
}

// Top left: the route map with the vehicle, and the road ahead below it.
void draw_map_and_ahead(ImDrawList* dl, const DashboardData& d) {
  const float mx = 12, my = 12, ms = 190;
  dl->AddRectFilled({mx, my}, {mx + ms, my + ms}, kPanel, 6);
  if (d.map_x.size() > 1) {
    const auto [x0, x1] = std::minmax_element(d.map_x.begin(), d.map_x.end());
    const auto [y0, y1] = std::minmax_element(d.map_y.begin(), d.map_y.end());
    const float span = std::max({*x1 - *x0, *y1 - *y0, 1.0f});
    const float sc = (ms - 20) / span;
    const float ox = mx + 10 + (ms - 20 - (*x1 - *x0) * sc) / 2 - *x0 * sc;
    const float oy = my + 10 + (ms - 20 - (*y1 - *y0) * sc) / 2 + *y1 * sc;
    std::vector<ImVec2> pts;
    for (std::size_t i = 0; i < d.map_x.size(); ++i)
      pts.push_back({ox + d.map_x[i] * sc, oy - d.map_y[i] * sc});
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), kDim, 0, 2.0f);
    const float vx = static_cast<float>(d.live.x_m), vy = static_cast<float>(d.live.y_m),
                yaw = static_cast<float>(d.live.yaw_rad);
    const ImVec2 v{ox + vx * sc, oy - vy * sc};
    dl->AddCircleFilled(v, 5, kRed, 12);
    dl->AddLine(v, {v.x + 12 * std::cos(yaw), v.y - 12 * std::sin(yaw)}, kRed, 2);
  }
  // The road ahead: curvature (bars, left up) and grade (line) over the next few hundred m.
  const float ax = mx, ay = my + ms + 8, aw = ms, ah = 70;
  dl->AddRectFilled({ax, ay}, {ax + aw, ay + ah}, kPanel, 6);
  text(dl, ax + 6, ay + 2, kDim, "ahead: curve, grade");
  const float mid = ay + ah / 2 + 6;
  dl->AddLine({ax + 4, mid}, {ax + aw - 4, mid}, rgba(80, 80, 80));
  const std::size_t na = d.ahead_k.size();
  for (std::size_t i = 0; i < na; ++i) {
    const float x =
        ax + 6 +
        (aw - 12) * static_cast<float>(i) / static_cast<float>(std::max<std::size_t>(na, 1));
    const float k = std::clamp(d.ahead_k[i] * 600.0f, -25.0f, 25.0f);  // 1/40 m fills the bar
    dl->AddLine({x, mid}, {x, mid - k}, std::fabs(d.ahead_k[i]) > 1.0f / 60 ? kAmber : kGreen,
                2.0f);
    if (i + 1 < d.ahead_grade.size()) {
      const float x2 = ax + 6 + (aw - 12) * static_cast<float>(i + 1) / static_cast<float>(na);
      dl->AddLine({x, mid - std::clamp(d.ahead_grade[i] * 150.0f, -25.0f, 25.0f)},
                  {x2, mid - std::clamp(d.ahead_grade[i + 1] * 150.0f, -25.0f, 25.0f)}, kBlue,
                  1.5f);
    }
  }
}

// Top right: the simulator's state and timing.
void draw_status(ImDrawList* dl, const DashboardData& d, float W, float fs) {
  const float tw = 250, tx = W - tw - 12, ty = 12;
  dl->AddRectFilled({tx, ty}, {tx + tw, ty + fs * 7.6f}, kPanel, 6);
  float y = ty + 6;
  const auto line = [&](const std::string& s, ImU32 c) {
    text(dl, tx + 8, y, c, s);
    y += fs * 1.2f;
  };
  line(fmt::format("t {:.1f} s   x{:g}{}", d.live.time_s, d.time_scale, d.paused ? "  PAUSED" : ""),
       d.paused ? kAmber : kText);
  line(fmt::format("{} {}", d.autopilot ? "AUTOPILOT" : "driver:", d.autopilot ? "" : d.device),
       d.autopilot ? kAmber : kText);
  line("camera: " + d.camera, kDim);
  if (!d.hide_wall_time) {
    line(fmt::format("physics {:.0f} us/frame", d.physics_us_per_frame), kDim);
    line(fmt::format("render {:.0f} fps", d.render_fps), kDim);
    line(fmt::format("late frames {} of {}", d.late_frames, d.frames),
         d.late_frames ? kAmber : kDim);
  }
}

void draw_layout(ImDrawList* dl, const DashboardData& d, float W, float H) {
  const float fs = ImGui::GetFontSize();
  const DialGeometry g = dial_in_layout(W, H);
  draw_speed_dial(dl, d, g, fs);
  draw_left_panel(dl, d, g, H, fs);
  draw_right_panels(dl, d, g, H, fs);
  draw_map_and_ahead(dl, d);
  draw_status(dl, d, W, fs);
  if (!d.message.empty()) text_centred(dl, W / 2, 30, kAmber, d.message, fs * 1.4f);
}

}  // namespace
}  // namespace iwdsim::window
