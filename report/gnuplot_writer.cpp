#include "report/gnuplot_writer.h"

#include <filesystem>
#include <regex>

#include <fmt/format.h>

#include "common/atomic_file.h"

namespace codelevel::report {

namespace {

using namespace plot;

// `n` as the script prints it.
std::string number(const Number& n) {
  if (n.fixed) return fmt::format("{:.{}f}", n.value, n.digits);
  if (n.digits <= 0) return fmt::format("{}", n.value);
  return fmt::format("{:.{}g}", n.value, n.digits);
}

// The axis name in a command ("x" in `set xrange`; "" for every axis, as in `set tics`).
const char* axis_name(Axis a) {
  switch (a) {
    case Axis::x:
      return "x";
    case Axis::y:
      return "y";
    case Axis::xy:
      return "xy";
    case Axis::all:
      return "";
  }
  return "";
}

const char* coordinates_name(Coordinates c) {
  switch (c) {
    case Coordinates::screen:
      return "screen";
    case Coordinates::graph:
      return "graph";
    case Coordinates::data:
      return "first";
  }
  return "screen";
}

const char* halign_name(HAlign h) {
  switch (h) {
    case HAlign::left:
      return "left";
    case HAlign::center:
      return "center";
    case HAlign::right:
      return "right";
  }
  return "left";
}

const char* valign_name(VAlign v) {
  switch (v) {
    case VAlign::top:
      return "top";
    case VAlign::center:
      return "center";
    case VAlign::bottom:
      return "bottom";
  }
  return "top";
}

std::string point(const Point& p) {
  return fmt::format("{} {}, {} {}", coordinates_name(p.x_in), number(p.x),
                     coordinates_name(p.y_in), number(p.y));
}

std::string offset(const std::optional<Offset>& o) {
  return o ? fmt::format(" offset {:g},{:g}", o->x, o->y) : std::string();
}

std::string font(const std::optional<int>& px) {
  return px ? fmt::format(" font ',{}'", *px) : std::string();
}

// The line and point attributes of `s`; `colour_word` is "lc" (lines, points) or "fc" (fills);
// `variable` takes each row's colour from the data.
std::string style(const LineStyle& s, bool variable, const char* colour_word = "lc") {
  std::string out;
  if (s.point_type) out += fmt::format(" pt {}", *s.point_type);
  if (s.point_size) out += fmt::format(" ps {:g}", *s.point_size);
  if (s.dash) out += fmt::format(" dt {}", *s.dash);
  const std::string width = s.width ? fmt::format(" lw {:g}", *s.width) : std::string();
  std::string colour;
  if (variable) {
    colour = fmt::format(" {} rgb variable", colour_word);
  } else if (!s.colour.empty()) {
    colour = fmt::format(" {} rgb {}", colour_word, gnuplot_quote(s.colour));
  }
  return out + (s.colour_before_width ? colour + width : width + colour);
}

struct SettingText {
  std::string operator()(const Encoding&) const { return "set encoding utf8\n"; }
  std::string operator()(const Title& t) const {
    return "set title " + gnuplot_quote(t.text) + (t.markup ? "" : " noenhanced") +
           offset(t.offset) + font(t.font_px) + "\n";
  }
  std::string operator()(const AxisLabel& l) const {
    return fmt::format("set {}label ", axis_name(l.axis)) + gnuplot_quote(l.text) +
           (l.markup ? "" : " noenhanced") + offset(l.offset) + font(l.font_px) + "\n";
  }
  std::string operator()(const Range& r) const {
    return fmt::format("set {}range [{}:{}]\n", axis_name(r.axis), r.lo ? number(*r.lo) : "*",
                       r.hi ? number(*r.hi) : "*");
  }
  std::string operator()(const Autoscale& a) const {
    return fmt::format("set autoscale {}{}\n", axis_name(a.axis), a.fix ? "fix" : "");
  }
  std::string operator()(const Ticks& t) const {
    std::string at;
    if (std::holds_alternative<AutoTicks>(t.at)) {
      at = "autofreq";
    } else if (const auto* step = std::get_if<Number>(&t.at)) {
      at = number(*step);
    } else {
      const auto& list = std::get<std::vector<Tick>>(t.at);
      for (std::size_t i = 0; i < list.size(); ++i) {
        at += (i ? ", " : "") + gnuplot_quote(list[i].label) + " " + number(list[i].at);
      }
      at = "(" + at + ")";
    }
    return fmt::format("set {}tics {}\n", axis_name(t.axis), at);
  }
  std::string operator()(const TickStyle& s) const {
    std::string out = fmt::format("set {}tics", axis_name(s.axis));
    if (s.nomirror) out += " nomirror";
    if (s.scale) out += fmt::format(" scale {:g}", *s.scale);
    out += font(s.font_px);
    if (!s.markup) out += " noenhanced";
    return out + "\n";
  }
  std::string operator()(const TickFormat& f) const {
    return fmt::format("set format {} ", axis_name(f.axis)) + gnuplot_quote(f.printf_format) + "\n";
  }
  std::string operator()(const LogScale& l) const {
    return fmt::format("{} logscale {}\n", l.on ? "set" : "unset", axis_name(l.axis));
  }
  std::string operator()(const Grid& g) const {
    std::string out = "set grid";
    if (g.axis) out += fmt::format(" {}tics", axis_name(*g.axis));
    if (!g.colour.empty()) out += " lc rgb " + gnuplot_quote(g.colour);
    return out + "\n";
  }
  std::string operator()(const OpenBorder&) const { return "set border 3\n"; }
  std::string operator()(const Key& k) const {
    std::string out = "set key";
    if (k.at) out += " at " + point(*k.at);
    out += k.v_first ? fmt::format(" {} {}", valign_name(k.v), halign_name(k.h))
                     : fmt::format(" {} {}", halign_name(k.h), valign_name(k.v));
    if (k.horizontal) out += *k.horizontal ? " horizontal" : " vertical";
    if (k.max_rows) out += fmt::format(" maxrows {}", *k.max_rows);
    if (k.text_left_of_sample) out += " Left reverse";
    out += " noenhanced";
    if (k.sample_length) out += fmt::format(" samplen {:g}", *k.sample_length);
    out += font(k.font_px);
    if (k.spacing) out += fmt::format(" spacing {:g}", *k.spacing);
    if (k.width) out += fmt::format(" width {}", *k.width);
    return out + "\n";
  }
  std::string operator()(const FillStyle& f) const {
    return fmt::format("set style fill {}solid {:g} noborder\n",
                       f.transparent ? "transparent " : "", f.density);
  }
  std::string operator()(const TextBoxStyle& t) const {
    return fmt::format("set style textbox opaque noborder margins {:g},{:g}\n", t.margin_x,
                       t.margin_y);
  }
  std::string operator()(const BarWidth& b) const {
    return "set boxwidth " + number(b.width) + "\n";
  }
  std::string operator()(const ErrorBarEnds& e) const {
    return fmt::format("set bars {:g}\n", e.size);
  }
  std::string operator()(const RightRoom& r) const {
    return fmt::format("set offsets 0, graph {:g}, 0, 0\n", r.fraction);
  }
  std::string operator()(const Margins& m) const {
    std::string out;
    const std::pair<const char*, const std::optional<Number>*> sides[] = {
        {"l", &m.left}, {"r", &m.right}, {"t", &m.top}, {"b", &m.bottom}};
    for (const auto& [side, value] : sides) {
      if (*value) {
        out +=
            fmt::format("set {}margin {}{}\n", side, m.screen ? "at screen " : "", number(**value));
      }
    }
    return out;
  }
  std::string operator()(const Label& l) const {
    std::string out = fmt::format("set label {} ", l.id) + gnuplot_quote(l.text) + " at " +
                      point(l.at) + " " + halign_name(l.align);
    if (l.rotate_deg) out += fmt::format(" rotate by {:g}", *l.rotate_deg);
    if (!l.markup) out += " noenhanced";
    return out + font(l.font_px) + "\n";
  }
  std::string operator()(const VerticalLine& v) const {
    return fmt::format("set arrow {} from first {}, graph 0 to first {}, graph 1 nohead", v.id,
                       number(v.x), number(v.x)) +
           style(v.style, false) + (v.front ? " front" : "") + "\n";
  }
  std::string operator()(const Hide& h) const {
    switch (h.element) {
      case Element::title:
        return "unset title\n";
      case Element::key:
        return "unset key\n";
      case Element::xlabel:
        return "unset xlabel\n";
      case Element::ylabel:
        return "unset ylabel\n";
      case Element::border:
        return "unset border\n";
      case Element::tics:
        return "unset tics\n";
      case Element::grid:
        return "unset grid\n";
      case Element::vertical_line:
        return fmt::format("unset arrow {}\n", h.id);
      case Element::label:
        return fmt::format("unset label {}\n", h.id);
    }
    return "";
  }
};

std::string column(const Column& c) {
  if (c.constant) return "(" + number(*c.constant) + ")";
  if (c.divide_by) return fmt::format("(${}/{:g})", c.index, *c.divide_by);
  if (c.add) return fmt::format("(${}{:+g})", c.index, *c.add);
  return std::to_string(c.index);
}

// One series of a plot command; `data_file` is the figure's quoted data file name.
std::string series_text(const Series& s, const std::string& data_file) {
  std::string out;
  switch (s.source) {
    case Source::data: {
      out = data_file;
      if (s.block) out += fmt::format(" index {}", *s.block);
      std::string using_;
      for (const Column& c : s.columns) using_ += (using_.empty() ? "" : ":") + column(c);
      if (s.colour_column) using_ += fmt::format(":{}", *s.colour_column);
      if (s.tick_label_column) using_ += fmt::format(":ytic({})", *s.tick_label_column);
      out += " using " + using_;
      break;
    }
    case Source::function:
      out = number(s.coefficient) + (s.power == 1 ? "*x" : "");
      break;
    case Source::key_only:
      out = "keyentry";
      break;
    case Source::nothing:
      return "NaN notitle";
  }
  const bool variable = s.colour_column.has_value();
  switch (s.kind) {
    case Kind::lines:
      out += " with lines" + style(s.style, variable);
      break;
    case Kind::steps:
      out += " with steps" + style(s.style, variable);
      break;
    case Kind::band:
      out += " with filledcurves" + style(s.style, variable, "fc");
      if (s.fill_density) {
        out += fmt::format(" fs transparent solid {:g} noborder", *s.fill_density);
      }
      break;
    case Kind::points:
      out += " with points" + style(s.style, variable);
      break;
    case Kind::bars:
      out += " with boxes" + style(s.style, variable);
      break;
    case Kind::xerror_bars:
      out += " with xerrorbars" + style(s.style, variable);
      break;
    case Kind::xy_boxes:
      out += " with boxxyerror" + style(s.style, variable);
      break;
    case Kind::labels:
      out += std::string(" with labels ") + halign_name(s.text_align) + offset(s.text_offset) +
             (s.boxed ? " boxed" : "") + font(s.font_px);
      break;
    case Kind::key_text:
      break;
  }
  return out + (s.title ? " title " + gnuplot_quote(*s.title) : std::string(" notitle"));
}

std::string cell_text(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) return fmt::format("{:g}", *d);
  if (const auto* i = std::get_if<long long>(&c)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&c)) {
    std::string out = "\"";
    for (char ch : *s) {
      if (ch != '"') out += ch;
    }
    return out + "\"";
  }
  return "NaN";
}

}  // namespace

std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string svg_terminal(int width, int height, int font_px) {
  return fmt::format(
      "set terminal svg size {},{} dynamic enhanced font 'Helvetica,{}' background rgb 'white'\n",
      width, height, font_px);
}

std::string gnuplot_script(const FigureSpec& figure) {
  std::string gp =
      svg_terminal(figure.canvas.width_px, figure.canvas.height_px, figure.canvas.font_px);
  if (figure.utf8) gp += "set encoding utf8\n";
  gp += "set output " + gnuplot_quote(figure.id + ".svg") + "\n";
  if (figure.multiplot) {
    gp += "set multiplot";
    if (figure.multiplot->title) gp += " title " + gnuplot_quote(*figure.multiplot->title);
    if (figure.multiplot->title) gp += " noenhanced";
    gp += font(figure.multiplot->font_px) + "\n";
  }
  const std::string data_file = gnuplot_quote(figure.id + ".dat");
  for (const Panel& p : figure.panels) {
    for (const Setting& s : p.settings) gp += std::visit(SettingText{}, s);
    gp += "plot ";
    for (std::size_t i = 0; i < p.series.size(); ++i) {
      gp += (i ? ", \\\n     " : "") + series_text(p.series[i], data_file);
    }
    gp += "\n";
    for (const Setting& s : p.after) gp += std::visit(SettingText{}, s);
  }
  if (figure.multiplot) gp += "unset multiplot\n";
  return gp;
}

std::string gnuplot_data(const Data& data) {
  std::string out;
  for (const DataBlock& b : data.blocks) {
    for (const std::string& c : b.comments) out += "# " + c + "\n";
    for (const std::vector<Cell>& row : b.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) out += (i ? " " : "") + cell_text(row[i]);
      out += "\n";
    }
    if (data.indexed) out += "\n\n";
  }
  return out;
}

std::string write_gnuplot_figure(const FigureSpec& figure, const std::string& dir) {
  const std::filesystem::path d(dir);
  if (!figure.data.blocks.empty()) {
    write_file_atomically((d / (figure.id + ".dat")).string(), gnuplot_data(figure.data));
  }
  write_file_atomically((d / (figure.id + ".gp")).string(), gnuplot_script(figure));
  return figure.id + ".gp";
}

std::string pdf_script(const std::string& svg_script, const std::string& pdf_name) {
  static const std::regex terminal_line(
      R"(set terminal svg size (\d+),(\d+)[^\n]*font '([^',]*),([0-9.]+)'[^\n]*)");
  static const std::regex output_line(R"(set output '[^'\n]*\.svg')");
  std::string out;
  std::sregex_iterator it(svg_script.begin(), svg_script.end(), terminal_line), end;
  std::size_t at = 0;
  for (; it != end; ++it) {
    const std::smatch& m = *it;
    out += svg_script.substr(at, m.position(0) - at);
    out += fmt::format(
        "set terminal pdfcairo size {:.3f}in,{:.3f}in enhanced font '{},{:g}' fontscale 1 "
        "linewidth 0.75",
        std::stod(m[1]) / Canvas::kPxPerInch, std::stod(m[2]) / Canvas::kPxPerInch, m[3].str(),
        std::stod(m[4]) * 0.75);
    at = m.position(0) + m.length(0);
  }
  out += svg_script.substr(at);
  return std::regex_replace(out, output_line, "set output " + gnuplot_quote(pdf_name));
}

}  // namespace codelevel::report
