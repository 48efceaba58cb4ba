// The plot of a grasp's run; see run_plot.hpp.
#include "run_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <ostream>

namespace graspd::graspctl {

namespace {

constexpr double kWidth = 1100, kLeft = 80, kRight = 150, kPanelHeight = 170, kGap = 40, kTop = 50;
const char* const kFingerColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f"};
const char* const kBandColours[] = {"#f3f3f3", "#e4edf7"};

std::string number(double v, const char* fmt = "%.3g") {
  char s[32];
  std::snprintf(s, sizeof s, fmt, v);
  return s;
}

const char* colour(std::size_t i) { return kFingerColours[i % (sizeof kFingerColours / sizeof *kFingerColours)]; }

// One panel: its place on the page and the range of its values.
struct Panel {
  double top = 0.0;
  double lo = 0.0, hi = 1.0;
  double y(double v) const { return top + kPanelHeight * (1.0 - (v - lo) / (hi - lo)); }
};

// A 0 … max range with a little headroom (or lo … hi for signed values).
Panel panel(int index, double lo, double hi) {
  Panel p;
  p.top = kTop + index * (kPanelHeight + kGap);
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.05 * (hi - lo);
  p.lo = lo < 0.0 ? lo - pad : lo;
  p.hi = hi + pad;
  return p;
}

}  // namespace

void RunPlot::add(const graspd::GraspStatus& s) {
  if (samples_.empty()) {
    first_ns_ = s.stamp_ns();
    for (const graspd::FingerStatus& f : s.fingers()) fingers_.push_back(f.finger());
  }
  Sample sample;
  sample.t = static_cast<double>(s.stamp_ns() - first_ns_) * 1e-9;
  if (!samples_.empty() && sample.t < samples_.back().t) return;  // a stale best-effort sample
  sample.state = s.state() == "TASK" ? "TASK " + std::to_string(s.task_state()) : s.state();
  for (const graspd::FingerStatus& f : s.fingers()) {
    sample.normal_force.push_back(f.normal_force());
    sample.contact.push_back(f.contact());
  }
  sample.torque = s.joint_torques();
  sample.latency_p99 = s.loop().wake_latency_p99() * 1e6;
  sample.latency_max = s.loop().wake_latency_max() * 1e6;
  samples_.push_back(std::move(sample));
}

// The drawing's pieces, on one page of panels sharing the time axis.
struct RunPlot::Page {
  std::ostream& out;
  const std::vector<Sample>& samples;
  double duration = 1.0;
  double x(double t) const { return kLeft + (kWidth - kLeft - kRight) * t / duration; }

  void frame(const Panel& p, const std::string& label, bool ticks) const {
    out << "<rect x=\"" << kLeft << "\" y=\"" << p.top << "\" width=\"" << kWidth - kLeft - kRight << "\" height=\""
        << kPanelHeight << "\" fill=\"none\" stroke=\"#444\"/>\n"
        << "<text x=\"12\" y=\"" << p.top + kPanelHeight / 2 << "\" transform=\"rotate(-90 12 " << p.top + kPanelHeight / 2
        << ")\" text-anchor=\"middle\">" << label << "</text>\n";
    if (ticks)
      for (double v : {p.lo, 0.5 * (p.lo + p.hi), p.hi})
        out << "<text x=\"" << kLeft - 4 << "\" y=\"" << p.y(v) + 4 << "\" text-anchor=\"end\">" << number(v) << "</text>\n";
  }
  void line(const Panel& p, const std::function<double(const Sample&)>& value, const char* stroke, double width) const {
    out << "<polyline fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << width << "\" points=\"";
    for (const Sample& s : samples) out << number(x(s.t), "%.1f") << "," << number(p.y(value(s)), "%.1f") << " ";
    out << "\"/>\n";
  }
  void label(double x_at, double y_at, const std::string& text, const char* fill, const char* anchor = "start") const {
    out << "<text x=\"" << x_at << "\" y=\"" << y_at << "\" fill=\"" << fill << "\" text-anchor=\"" << anchor << "\">" << text
        << "</text>\n";
  }
  // The sequencer's states as bands from `top` to `bottom`, named above them.
  void bands(double top, double bottom) const {
    for (std::size_t i = 0, band = 0; i < samples.size(); ++band) {
      std::size_t j = i;
      while (j < samples.size() && samples[j].state == samples[i].state) ++j;
      const double x0 = x(samples[i].t), x1 = x(j < samples.size() ? samples[j].t : duration);
      out << "<rect x=\"" << x0 << "\" y=\"" << top << "\" width=\"" << std::max(x1 - x0, 0.5) << "\" height=\""
          << bottom - top << "\" fill=\"" << kBandColours[band % 2] << "\"/>\n"
          << "<text x=\"" << x0 + 2 << "\" y=\"" << top - 6 << "\" font-size=\"9\" transform=\"rotate(-30 " << x0 + 2
          << " " << top - 6 << ")\">" << samples[i].state << "</text>\n";
      i = j;
    }
  }
  void timeAxis(double bottom) const {
    for (int k = 0; k <= 10; ++k) label(x(duration * k / 10.0), bottom + 16, number(duration * k / 10.0, "%.1f"), "black", "middle");
    label((kLeft + kWidth - kRight) / 2, bottom + 34, "time (s)", "black", "middle");
  }
};

void RunPlot::writeSvg(std::ostream& out, const std::string& title) const {
  Page page{out, samples_, samples_.empty() ? 1.0 : std::max(samples_.back().t, 1e-3)};
  double force_max = 0.0, torque_lo = 0.0, torque_hi = 0.0, latency_max = 0.0;
  for (const Sample& s : samples_) {
    for (double f : s.normal_force) force_max = std::max(force_max, f);
    for (double t : s.torque) torque_lo = std::min(torque_lo, t), torque_hi = std::max(torque_hi, t);
    latency_max = std::max(latency_max, s.latency_max);
  }
  const Panel forces = panel(0, 0.0, force_max), torques = panel(1, torque_lo, torque_hi);
  const Panel contacts = panel(2, 0.0, static_cast<double>(std::max<std::size_t>(fingers_.size(), 1)));
  const Panel latency = panel(3, 0.0, latency_max);
  const double bottom = latency.top + kPanelHeight;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << bottom + 50
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kLeft << "\" y=\"22\" font-size=\"16\">" << title << "</text>\n";
  page.bands(kTop, bottom);
  page.frame(forces, "normal force (N)", true);
  page.frame(torques, "joint torque (N·m)", true);
  page.frame(contacts, "contact", false);
  page.frame(latency, "wake latency (µs)", true);
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    auto at = [f](const std::vector<double>& v) { return f < v.size() ? v[f] : 0.0; };
    page.line(forces, [&](const Sample& s) { return at(s.normal_force); }, colour(f), 1.5);
    page.line(contacts, [&](const Sample& s) {
      return static_cast<double>(f) + ((f < s.contact.size() && s.contact[f]) ? 0.8 : 0.1);
    }, colour(f), 1.5);
    page.label(kWidth - kRight + 10, forces.top + 16 * (f + 1), fingers_[f], colour(f));
    page.label(kLeft - 4, contacts.y(static_cast<double>(f) + 0.45) + 4, fingers_[f], colour(f), "end");
  }
  // Each finger's joints in its colour.
  const std::size_t joints = samples_.empty() ? 0 : samples_.front().torque.size();
  const std::size_t per_finger = fingers_.empty() ? 1 : std::max<std::size_t>(joints / fingers_.size(), 1);
  for (std::size_t j = 0; j < joints; ++j)
    page.line(torques, [j](const Sample& s) { return j < s.torque.size() ? s.torque[j] : 0.0; }, colour(j / per_finger), 0.8);
  page.line(latency, [](const Sample& s) { return s.latency_p99; }, "#1f77b4", 1.5);
  page.line(latency, [](const Sample& s) { return s.latency_max; }, "#d62728", 1.0);
  page.label(kWidth - kRight + 10, latency.top + 16, "p99", "#1f77b4");
  page.label(kWidth - kRight + 10, latency.top + 32, "max", "#d62728");
  page.timeAxis(bottom);
  out << "</svg>\n";
}

}  // namespace graspd::graspctl
