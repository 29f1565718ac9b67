// A figure as data: its canvas, panels (one, or several laid out by a multiplot), each panel's
// settings (axes, ticks, key, margins, labels, reference lines) and series (lines, bands,
// points, bars, error bars, labels), and the data blocks the series read. A figure's code says
// what to draw; report/gnuplot_writer.h is the one place that spells it as gnuplot.
//
// Settings are an ordered list, not fields: in a multiplot each panel inherits what the panels
// before it set, so a panel lists only what it changes (and what it hides), in order.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace codelevel::report::plot {

// A number as the script prints it: `digits` significant digits (6 is printf's %g, 17 round-trips
// any double, 0 the shortest text that round-trips), or `digits` decimals when `fixed`.
struct Number {
  double value = 0.0;  // [the quantity's unit]
  int digits = 6;      // significant digits, or decimals when fixed
  bool fixed = false;  // print `digits` decimals
};

// `v` printed with 6 significant digits (%g).
inline Number num(double v) { return Number{v, 6, false}; }

// `v` printed as the shortest text that reads back as `v`.
inline Number shortest(double v) { return Number{v, 0, false}; }

// `v` printed with 17 significant digits (a double's exact value).
inline Number exact(double v) { return Number{v, 17, false}; }

// `v` printed with `n` decimals.
inline Number decimals(double v, int n) { return Number{v, n, true}; }

// The axis (or axes) a setting applies to; `all` is every axis at once.
enum class Axis { x, y, xy, all };

// A shift of a text from its place [character widths, character heights].
struct Offset {
  double x = 0.0;  // [character widths]
  double y = 0.0;  // [character heights]
};

// What a coordinate is measured in: the canvas (0..1), the plot area (0..1) or the x/y data.
enum class Coordinates { screen, graph, data };

// A point of the canvas, plot area or data.
struct Point {
  Coordinates x_in = Coordinates::screen;  // what `x` is measured in
  Number x{};                              // [x_in's unit]
  Coordinates y_in = Coordinates::screen;  // what `y` is measured in
  Number y{};                              // [y_in's unit]
};

// Horizontal alignment of a text (or of the key).
enum class HAlign { left, center, right };

// Vertical alignment of the key.
enum class VAlign { top, center, bottom };

// Text in UTF-8 (for τ, π, ε, δ, ‖).
struct Encoding {};

// The panel's title (or, with `Figure::multiplot`, the panel's own title under the figure's).
struct Title {
  std::string text{};
  bool markup = false;             // gnuplot's enhanced text (subscripts); false: printed as is
  std::optional<Offset> offset{};  // shift from the default place
  std::optional<int> font_px{};    // font size [px]; default: the canvas font
};

// The label of an axis.
struct AxisLabel {
  Axis axis = Axis::x;  // x or y
  std::string text{};   // "" keeps the space of a label but prints none
  bool markup = true;   // enhanced text (subscripts); false: printed as is
  std::optional<Offset> offset{};
  std::optional<int> font_px{};  // [px]
};

// The range of an axis; an open end is autoscaled.
struct Range {
  Axis axis = Axis::x;
  std::optional<Number> lo{};  // nullopt: from the data [axis unit]
  std::optional<Number> hi{};  // nullopt: from the data [axis unit]
};

// Autoscaling of an axis; `fix` stops at the data's ends instead of the next tick.
struct Autoscale {
  Axis axis = Axis::x;
  bool fix = false;
};

// One labelled tick.
struct Tick {
  std::string label{};  // the text under (or beside) the tick
  Number at{};          // [axis unit]
};

// Automatic tick positions.
struct AutoTicks {};

// The ticks of an axis: automatic, every `step`, or a list.
struct Ticks {
  Axis axis = Axis::x;
  std::variant<AutoTicks, Number, std::vector<Tick>> at{};  // Number: the interval [axis unit]
};

// How ticks look: on the plot's far side too or not, their length, their font.
struct TickStyle {
  Axis axis = Axis::all;
  bool nomirror = false;          // no ticks on the top and right borders
  std::optional<double> scale{};  // tick length relative to the default; 0 hides the marks
  std::optional<int> font_px{};   // [px]
  bool markup = true;             // false: tick labels printed as is
};

// The printf format of an axis's tick labels ("%g").
struct TickFormat {
  Axis axis = Axis::y;
  std::string printf_format{};
};

// A logarithmic axis (or, `on` false, back to linear).
struct LogScale {
  Axis axis = Axis::y;
  bool on = true;
};

// Grid lines at the ticks of `axis` (all axes if nullopt), in `colour` ("" default).
struct Grid {
  std::optional<Axis> axis{};
  std::string colour{};  // "#rrggbb" or ""
};

// Only the bottom and left borders.
struct OpenBorder {};

// The key (legend): where, how its entries run, its font.
struct Key {
  std::optional<Point> at{};  // the key's anchor; nullopt: inside the plot at h, v
  HAlign h = HAlign::right;
  VAlign v = VAlign::top;
  bool v_first = false;                   // spell the vertical place first ("top left")
  std::optional<bool> horizontal{};       // entries in a row (true) or a column (false)
  std::optional<int> max_rows{};          // most rows of entries
  bool text_left_of_sample = false;       // left-justified text, then the sample
  std::optional<double> sample_length{};  // [character widths]
  std::optional<int> font_px{};           // [px]
  std::optional<double> spacing{};        // line spacing [times the font height]
  std::optional<int> width{};             // extra width of each entry [character widths]
};

// The fill of bands and bars: `density` of the colour, see-through if `transparent`, no border.
struct FillStyle {
  double density = 1.0;  // [0, 1]
  bool transparent = false;
};

// Boxed labels have an opaque box without border, `margin_x` x `margin_y` around the text.
struct TextBoxStyle {
  double margin_x = 1.0;  // [character widths]
  double margin_y = 1.0;  // [character heights]
};

// The width of a bar [x units].
struct BarWidth {
  Number width{};
};

// The size of an error bar's end marks [relative to the default].
struct ErrorBarEnds {
  double size = 1.0;
};

// Room beyond the data on the right of the plot [fraction of the plot's width].
struct RightRoom {
  double fraction = 0.0;
};

// The plot area's edges: on the canvas (0..1) if `screen`, else in character units.
struct Margins {
  std::optional<Number> left{}, right{}, top{}, bottom{};
  bool screen = true;
};

// How a line or a point looks. Each field unset is gnuplot's default.
struct LineStyle {
  std::optional<int> point_type{};     // gnuplot's point type (7 a filled circle, 5 a square)
  std::optional<double> point_size{};  // [relative to the default]; 0 draws nothing
  std::optional<int> dash{};           // gnuplot's dash type (2 dashed, 3 dotted)
  std::optional<double> width{};       // line width [relative to the default]
  std::string colour{};                // "#rrggbb", "#aarrggbb" (aa transparency), a name, or ""
  // Spell the colour before the width. Only the committed learning-curve, performance-profile
  // and Pareto scripts do; the flag keeps them byte-identical until they are next regenerated.
  bool colour_before_width = false;
};

// A text at a point of the canvas, plot or data.
struct Label {
  int id = 1;  // the label's number (to hide it later)
  std::string text{};
  Point at{};
  HAlign align = HAlign::left;
  std::optional<double> rotate_deg{};  // [degrees counter-clockwise]
  bool markup = true;                  // false: printed as is
  std::optional<int> font_px{};        // [px]
};

// A vertical line at x over the whole height of the plot.
struct VerticalLine {
  int id = 1;  // the line's number (to hide it later)
  Number x{};  // [x units]
  LineStyle style{};
  bool front = false;  // drawn over the series
};

// What a setting hides.
enum class Element { title, key, xlabel, ylabel, border, tics, grid, vertical_line, label };

// Hides `element` (for a vertical line or label, number `id`).
struct Hide {
  Element element = Element::title;
  int id = 0;
};

// One setting of a panel.
using Setting = std::variant<Encoding, Title, AxisLabel, Range, Autoscale, Ticks, TickStyle,
                             TickFormat, LogScale, Grid, OpenBorder, Key, FillStyle, TextBoxStyle,
                             BarWidth, ErrorBarEnds, RightRoom, Margins, Label, VerticalLine, Hide>;

// A column a series reads: column `index` of the data (1-based), divided by `divide_by`, plus
// `add`; or the constant `constant` at every row.
struct Column {
  int index = 1;
  std::optional<double> divide_by{};
  std::optional<double> add{};
  std::optional<Number> constant{};
};

// Columns `indices` of the data as they are.
inline std::vector<Column> columns(std::initializer_list<int> indices) {
  std::vector<Column> out;
  for (int i : indices) out.push_back(Column{i, std::nullopt, std::nullopt, std::nullopt});
  return out;
}

// Where a series comes from: a data block, the function coefficient * x^power, a key entry
// alone, or nothing (a plot without series, to draw only a key).
enum class Source { data, function, key_only, nothing };

// How a series is drawn.
enum class Kind {
  lines,        // a line through the points
  steps,        // a step function
  band,         // the area between two y columns (x, lo, hi)
  points,       // a marker per row
  bars,         // a vertical bar per row (x, height)
  xerror_bars,  // a marker with a horizontal error bar (x, y, lo, hi)
  xy_boxes,     // a box per row (x, y, x lo, x hi, y lo, y hi)
  labels,       // a text per row (x, y, text)
  key_text,     // only a key entry's text, no sample (Source::key_only)
};

// One series of a panel's plot.
struct Series {
  Source source = Source::data;
  std::optional<std::size_t> block{};      // the data block read; nullopt: the data's only block
  std::vector<Column> columns{};           // in the kind's order
  std::optional<int> colour_column{};      // the colour (0xrrggbb) of each row from this column
  std::optional<int> tick_label_column{};  // y tick labels from this column
  Number coefficient{};                    // Source::function: coefficient * x^power
  int power = 0;                           // Source::function: 0 or 1
  Kind kind = Kind::lines;
  LineStyle style{};
  std::optional<double> fill_density{};  // band: its own see-through fill [0, 1]
  HAlign text_align = HAlign::left;      // labels
  std::optional<Offset> text_offset{};   // labels
  bool boxed = false;                    // labels: in a box (TextBoxStyle)
  std::optional<int> font_px{};          // labels [px]
  std::optional<std::string> title{};    // the key entry; nullopt: none
};

// One panel: what it sets, what it plots, what it sets after plotting.
struct Panel {
  std::vector<Setting> settings{};
  std::vector<Series> series{};
  std::vector<Setting> after{};
};

// A value in a data file: a number, an integer, a text, or missing (which gnuplot skips).
struct Missing {};
using Cell = std::variant<double, long long, std::string, Missing>;

// One block of a data file: comment lines above its rows.
struct DataBlock {
  std::vector<std::string> comments{};  // without the leading "# "
  std::vector<std::vector<Cell>> rows{};
};

// The data file of a figure.
struct Data {
  std::vector<DataBlock> blocks{};
  bool indexed = true;  // blocks separated so that series can pick one by index
};

// The canvas [SVG px at 96 px per inch] and its font.
struct Canvas {
  static constexpr double kPxPerInch = 96.0;  // SVG px per inch of the PDF beside it
  int width_px = 640;
  int height_px = 480;
  int font_px = 12;  // the canvas font [px]; 12 px are 9 pt in the PDF

  // The width [in] of the PDF drawn beside the SVG.
  double width_in() const { return width_px / kPxPerInch; }
  // The height [in] of the PDF drawn beside the SVG.
  double height_in() const { return height_px / kPxPerInch; }
};

// Several panels on one canvas, under one title.
struct Multiplot {
  std::optional<std::string> title{};  // printed as is
  std::optional<int> font_px{};        // the title's font [px]
};

// A figure: what the report shows (title, caption) and what gnuplot draws.
struct FigureSpec {
  std::string id{};                   // file stem of the .gp, .dat and .svg
  std::string title{};                // one-line title in the report
  std::string caption{};              // what is plotted and how
  std::vector<std::string> legend{};  // after the caption, one line per mark or panel (none: {})
  Canvas canvas{};
  bool utf8 = false;                     // text in UTF-8 from the start
  std::optional<Multiplot> multiplot{};  // nullopt: one panel
  std::vector<Panel> panels{};
  Data data{};  // nothing written if there are no blocks
};

// Ten distinguishable colours (matplotlib's tab10), "#rrggbb".
extern const char* const kFigurePalette[10];

// The colour of algorithm `algo` ("ppo" blue, "ppo-m" orange, "ppo-noclip" green, "trpo" red,
// "trpo-plus" purple); any other by `fallback` from the palette's other five.
std::string algo_color(const std::string& algo, std::size_t fallback);

// `s` with every character other than letters, digits, '.' and '-' replaced by '_' (file stems).
std::string figure_file_stem(const std::string& s);

}  // namespace codelevel::report::plot
