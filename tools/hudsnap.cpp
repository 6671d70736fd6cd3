// hudsnap: renders a HUD layout to PNGs from a signals file, or previews it with a slider per signal.
//
//   hudsnap SCENARIO|LAYOUT.hud --signals FILE --out DIR [--size WxH]
//           [--background IMAGE|sky|soil|horizon|transparent]
//   hudsnap SCENARIO|LAYOUT.hud --preview [--size WxH]
//   hudsnap SCENARIO --task NAME [--signals FILE --out DIR | --preview]
//   hudsnap SCENARIO --camera cabin|chase|top --signals FILE --out DIR [--size WxH]
//
// With --task, the HUD is drawn as that task of the scenario shows it: its gauges shown and hidden,
// its highlights, blinks, title and messages (its rules evaluated on the signals of each frame), so
// a lesson can be checked before anyone drives it. The preview has a task slider as well.
// With --camera, the background is the scenario's 3D scene (its machine at rest in its world, drawn
// headless with OpenGL, tools/scene_view.h) from that camera, and the HUD sits on its windshield area.
//
// Signals files hold one frame per row (kSignalsFormat below, also in --help). Frames are written as
// frame_t<time>s.png (hud::frame_file_name: frame_t0012.500s.png), so they sort by time. The preview
// starts each slider at its sensor's nominal value and labels it with the value in the sensor's unit
// (hud/hud_sliders.h). Exit codes: 0 success, 2 bad input.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "dsl/dsl.h"
#include "hud/hud.h"
#include "hud/hud_signals_file.h"
#include "hud/hud_sliders.h"
#include "tools/last_resort.h"
#include "tools/scenario_hud.h"
#include "tools/scene_view.h"

namespace {

using namespace hudsim;

constexpr const char* kSignalsFormat =
    "Signals files (--signals): one frame per row.\n"
    "  CSV:  a header row of column names, then one row of numbers per frame; '#' starts a comment line.\n"
    "        A column is `time` (s, required) or a signal name, optionally with its unit in brackets:\n"
    "          time, engine.speed [rpm], cabin.roll [deg], bucket.mass\n"
    "          0.0,  1500,               2.5,              450\n"
    "        A column without a unit is in SI (rad/s, rad, m, m/s, kg; levels as fractions 0..1).\n"
    "  JSON: an array of flat objects of SI numbers: [{\"time\": 0.5, \"engine.speed\": 157.1}, ...]\n"
    "  A signal the layout does not draw is ignored with a note when it is a sensor of the machine the\n"
    "  input names (a scenario's, or the layout's import); any other name is an error (file:line:col).\n"
    "  Frames are written as frame_t<time>s.png (frame_t0012.500s.png): they sort by time up to 9999.999 s;\n"
    "  further frames at the same time get _2, _3, ...";

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

cv::Size parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw BadInput(fmt::format("--size: expected WxH between 16x16 and 8192x8192, got '{}'", s));
  return {w, h};
}

cv::Mat background(const std::string& spec, cv::Size size) {
  if (spec.empty()) return cv::Mat(size, CV_8UC3, cv::Scalar(58, 52, 48));
  if (spec == "sky" || spec == "soil") {
    cv::Mat m(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y) {
      double t = double(y) / std::max(1, size.height - 1);
      cv::Scalar c = spec == "sky" ? cv::Scalar(235 + 12 * t, 212 + 22 * t, 178 + 42 * t)
                                   : cv::Scalar(30 + 10 * t, 42 + 10 * t, 56 + 12 * t);
      m.row(y).setTo(c);
    }
    return m;
  }
  if (spec == "horizon") {  // bright sky over dark soil, the horizon at 45 % of the height
    cv::Mat m(size, CV_8UC3);
    const int horizon = static_cast<int>(0.45 * size.height);
    for (int y = 0; y < size.height; ++y) {
      if (y < horizon) {
        double t = double(y) / std::max(1, horizon - 1);
        m.row(y).setTo(cv::Scalar(225 + 22 * t, 190 + 44 * t, 150 + 72 * t));
      } else {
        double t = double(y - horizon) / std::max(1, size.height - horizon - 1);
        for (int x = 0; x < size.width; ++x) {
          double f = 0.5 + 0.5 * std::sin(0.09 * y * (1 + t) + 0.004 * x) * std::sin(0.013 * x + 0.02 * y);
          m.at<cv::Vec3b>(y, x) = {static_cast<uchar>(34 + 14 * f - 8 * t), static_cast<uchar>(50 + 16 * f - 10 * t),
                                   static_cast<uchar>(68 + 20 * f - 12 * t)};
        }
      }
    }
    return m;
  }
  cv::Mat img = cv::imread(spec, cv::IMREAD_COLOR);
  if (img.empty()) throw BadInput(fmt::format("--background: cannot read image '{}'", spec));
  cv::resize(img, img, size, 0, 0, cv::INTER_AREA);
  return img;
}

bool load_layout(const std::string& path, dsl::ContentTree& tree) {
  dsl::Session session;
  if (!tools::load_checked(session, path, tree, "hudsnap")) return false;  // refuses what hudlint refuses
  if (session.diags.warning_count() > 0) std::fputs(session.diags.render_text().c_str(), stderr);
  if (tree.hud_file < 0) {
    std::fprintf(stderr, "%s: error: neither a scenario nor a hud layout (it has no HUD to draw)\n", path.c_str());
    return false;
  }
  return true;
}

// The scenario's runtime over a bus of the machine's sensors, held at one task (hudsnap --task).
struct TaskView {
  engine::SignalBus bus;
  std::unique_ptr<engine::ScenarioRuntime> rt;
  std::vector<engine::SignalId> ids;  // per HudModel signal
  std::vector<hud::Highlight> highlight;
  TaskView(const dsl::ContentTree& tree, const hud::HudModel& model) {
    for (const auto& d : tree.machine.sensors.sensors) bus.add({d.name, "1", ""});
    rt = std::make_unique<engine::ScenarioRuntime>(tree.scenario, tree.world, tree.hud, bus);
    bus.freeze();
    for (const auto& n : model.signals()) {
      auto id = bus.find(n);
      ids.push_back(id ? *id : engine::SignalId{});
    }
  }
  void show(int task, std::span<const double> values, double t, std::size_t gauges, hud::FrameInput& in) {
    if (rt->task() != task) rt->enter_task(task, t);
    for (std::size_t i = 0; i < ids.size() && i < values.size(); ++i)
      if (ids[i].valid()) bus.set(ids[i], values[i]);
    rt->preview(t);
    tools::fill_frame(*rt, gauges, t, highlight, in);
  }
};

int task_index(const dsl::ScenarioDesc& sc, const std::string& name, const std::string& file) {
  std::string names;
  for (std::size_t i = 0; i < sc.tasks.size(); ++i) {
    if (sc.tasks[i].name == name) return static_cast<int>(i);
    names += (names.empty() ? "" : ", ") + sc.tasks[i].name;
  }
  throw BadInput(fmt::format("{}: error: --task: the scenario has no task '{}' (its tasks: {})", file, name, names));
}

// The slider labels under the HUD: "cabin.roll 2.3 deg", two columns.
void draw_slider_panel(const std::vector<hud::Slider>& sliders, std::span<const double> values, cv::Mat& panel) {
  panel.setTo(cv::Scalar(32, 30, 28));
  const int rows = static_cast<int>((sliders.size() + 1) / 2), row_h = panel.rows / std::max(1, rows);
  for (std::size_t k = 0; k < sliders.size(); ++k) {
    const int col = static_cast<int>(k) / std::max(1, rows), row = static_cast<int>(k) % std::max(1, rows);
    cv::putText(panel, sliders[k].label(values[k]), {12 + col * panel.cols / 2, row * row_h + row_h - 7},
                cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(236, 244, 250), 1, cv::LINE_AA);
  }
}

int preview(const hud::HudModel& model, const dsl::SensorCatalogue* sensors, cv::Size size, int max_frames,
            TaskView* view, const dsl::ScenarioDesc* sc, int first_task) {
  const std::string win = "hudsnap: " + model.layout().name;
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) {
    std::fprintf(stderr, "hudsnap: error: --preview needs a display (DISPLAY is not set)\n");
    return 2;
  }
  try {
    cv::namedWindow(win, cv::WINDOW_AUTOSIZE);
  } catch (const cv::Exception& e) {
    std::fprintf(stderr, "hudsnap: error: cannot open a window (no display?): %s\n", e.what());
    return 2;
  }
  // Each slider sweeps its sensor's range and starts at its nominal value; the panel under the HUD
  // shows every value in its sensor's unit.
  const std::vector<hud::Slider> sliders = hud::preview_sliders(model, sensors);
  for (const auto& sl : sliders) {
    cv::createTrackbar(sl.signal, win, nullptr, sl.steps);
    cv::setTrackbarPos(sl.signal, win, sl.position(sl.nominal));
  }
  if (view && sc && !sc->tasks.empty()) {
    cv::createTrackbar("task", win, nullptr, static_cast<int>(sc->tasks.size()) - 1);
    cv::setTrackbarPos("task", win, std::max(0, first_task));
  }
  hud::HudRenderer renderer(model);
  if (sc)
    for (const auto& b : sc->breakdowns)
      if (!b.image.empty()) renderer.preload_image(b.image);
  hud::NeedleFilter filter(model);
  hud::GaugeConditions conditions(model);
  std::vector<double> values(model.signals().size());
  cv::Mat bg = background("sky", size), frame, shown;
  const int panel_rows = static_cast<int>((sliders.size() + 1) / 2);
  cv::Mat panel(std::max(1, panel_rows) * 24, size.width, CV_8UC3);
  const double t0 = cv::getTickCount() / cv::getTickFrequency();
  double last = t0;
  while (true) {
    for (std::size_t s = 0; s < values.size(); ++s) values[s] = sliders[s].value(cv::getTrackbarPos(sliders[s].signal, win));
    double now = cv::getTickCount() / cv::getTickFrequency();
    filter.update(values, now - last);
    last = now;
    hud::FrameInput in;
    in.values = values;
    in.displayed = filter.displayed();
    in.time = now - t0;
    conditions.update(values, in.time);
    in.when = conditions.holds();
    if (view && sc && !sc->tasks.empty()) view->show(cv::getTrackbarPos("task", win), values, in.time, model.gauge_count(), in);
    bg.copyTo(frame);
    hud::composite_over(renderer.render(in, size), frame, {0, 0, size.width, size.height});
    draw_slider_panel(sliders, values, panel);
    cv::vconcat(frame, panel, shown);
    cv::imshow(win, shown);
    int key = cv::waitKey(30);
    if (key == 27 || key == 'q') break;
    if (max_frames > 0 && --max_frames == 0) break;
    if (cv::getWindowProperty(win, cv::WND_PROP_VISIBLE) < 1) break;
  }
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"hudsnap: render a HUD layout to PNG frames from a signals file, or preview it"};
  app.footer(kSignalsFormat);
  std::string input, signals, out_dir, size_text = "1280x720", bg_spec;
  bool show_preview = false;
  int preview_frames = 0;
  std::string task, camera;
  app.add_option("SCENARIO", input, "a scenario (its HUD) or a .hud layout file")->required();
  app.add_option("--camera", camera, "draw the scenario's 3D scene under the HUD from this camera: cabin, chase or top");
  app.add_option("--signals", signals, "CSV or JSON file: time plus signal values, one frame per row (format below)");
  app.add_option("--out", out_dir, "folder for the PNG frames");
  app.add_option("--size", size_text, "frame size WxH")->capture_default_str();
  app.add_option("--background", bg_spec, "image under the HUD, or sky, soil, horizon, transparent (default: plain)");
  app.add_flag("--preview", show_preview, "open a window with a slider per signal");
  app.add_option("--preview-frames", preview_frames, "close the preview after N frames (0: when closed)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--task", task, "draw the HUD as this task of the scenario shows it (highlights, blinks, messages)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    cv::Size size = parse_size(size_text);
    dsl::ContentTree tree;
    if (!load_layout(input, tree)) return 2;
    hud::HudModel model(tree.hud);
    std::unique_ptr<TaskView> view;
    int task_no = -1;
    if (!task.empty()) {
      if (tree.scenario_file < 0) throw BadInput(fmt::format("{}: error: --task needs a scenario (this is a HUD layout)", input));
      task_no = task_index(tree.scenario, task, input);
    }
    if (tree.scenario_file >= 0 && (task_no >= 0 || show_preview)) view = std::make_unique<TaskView>(tree, model);
    if (show_preview)
      return preview(model, tree.machine_file >= 0 ? &tree.machine.sensors : nullptr, size, preview_frames, view.get(),
                     tree.scenario_file >= 0 ? &tree.scenario : nullptr, task_no);
    if (signals.empty() || out_dir.empty()) throw BadInput("give --signals FILE and --out DIR (or --preview)");
    // The signals file is read like content: a regular file within the content size limit.
    dsl::Session reader;
    std::string text, why;
    if (!reader.read_file(signals, text, &why))
      throw BadInput(fmt::format("{}: error: cannot read the signals file: it {}", signals, why == "not found" ? "does not exist" : why));
    // Sensors of the input's machine that the layout does not draw are ignored with a note; their
    // dimensions check the columns' units.
    std::vector<std::string> known, notes;
    hud::SignalDims dims;
    if (tree.machine_file >= 0)
      for (const auto& d : tree.machine.sensors.sensors) {
        known.push_back(d.name);
        dims.emplace(d.name, d.dim);
      }
    std::vector<hud::SignalsRow> rows = hud::read_signals(model, signals, text, known, &notes, &dims);
    for (const auto& n : notes) std::fprintf(stderr, "%s\n", n.c_str());
    std::filesystem::create_directories(out_dir);
    const bool transparent = bg_spec == "transparent";
    cv::Mat bg = transparent ? cv::Mat() : background(bg_spec, size);
    hud::HudRenderer renderer(model);
    for (const auto& b : tree.scenario.breakdowns)
      if (!b.image.empty()) renderer.preload_image(b.image);
    cv::Rect area = hud::hud_area(model.layout().viewing, size);
    // The 3D scene under the HUD: the scenario's machine at rest in its world.
    std::unique_ptr<tools::JobContent> content;
    std::unique_ptr<physics::MachinePlugin> plugin;
    std::unique_ptr<tools::SceneRecorder> scene;
    if (!camera.empty()) {
      tools::camera_from_name(camera);  // an unknown name fails before anything is loaded
      if (tree.scenario_file < 0) throw BadInput(fmt::format("{}: error: --camera needs a scenario (its machine and world)", input));
      if (transparent) throw BadInput("--camera draws the scene under the HUD: it does not go with --background transparent");
      content = std::make_unique<tools::JobContent>(tools::load_job_content(input));
      plugin = std::make_unique<physics::MachinePlugin>();
      plugin->load(content->machine, content->world);
      tools::SceneOutputOptions o;
      o.camera = camera;
      o.size = size;
      scene = std::make_unique<tools::SceneRecorder>(*content, *plugin, o);
      area = scene->hud_area();
    }
    hud::GaugeConditions conditions(model);  // the rows are a time series: a `for` holds across them
    std::map<std::string, int> frames_at;  // frames written per time (their names)
    for (std::size_t k = 0; k < rows.size(); ++k) {
      hud::FrameInput in;
      in.values = rows[k].values;
      in.time = rows[k].time;
      conditions.update(rows[k].values, rows[k].time);
      in.when = conditions.holds();
      if (view) view->show(task_no, rows[k].values, rows[k].time, model.gauge_count(), in);
      const int repeat = frames_at[hud::frame_file_name(rows[k].time)]++;
      std::string name = (std::filesystem::path(out_dir) / hud::frame_file_name(rows[k].time, repeat)).string();
      bool ok;
      if (scene) {
        scene->capture(rows[k].time, 0.0, renderer.render(in, area.size()));
        ok = cv::imwrite(name, scene->last_frame());
      } else if (transparent) {
        ok = cv::imwrite(name, hud::unpremultiply(renderer.render(in, size)));
      } else {
        cv::Mat frame = bg.clone();
        hud::composite_over(renderer.render(in, area.size()), frame, area);
        ok = cv::imwrite(name, frame);
      }
      if (!ok) throw BadInput(fmt::format("cannot write '{}'", name));
    }
    std::printf("hudsnap: %zu frame%s written to %s\n", rows.size(), rows.size() == 1 ? "" : "s", out_dir.c_str());
    return 0;
  } catch (const hud::SignalsFileError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const tools::SceneUnavailable& e) {
    std::fprintf(stderr, "hudsnap: error: %s\n", e.what());
    return 2;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hudsnap: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  return hudsim::tools::run_guarded("hudsnap", [&] { return run(argc, argv); });
}
