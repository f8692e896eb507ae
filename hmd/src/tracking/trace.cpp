#include "gazelight/hmd/tracking/trace.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <utility>

#include <nlohmann/json.hpp>

#include "gazelight/platform/file_input.hpp"
#include "gazelight/platform/json_text.hpp"

namespace gazelight::hmd::tracking {
namespace {

constexpr std::string_view kCsvColumns = "t,x,y,z,qw,qx,qy,qz";
constexpr std::string_view kCsvColumnsWithSensor = "t,x,y,z,qw,qx,qy,qz,sensor,faults";

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

Error line_error(std::string_view name, std::size_t line, const std::string& what) {
  return Error{std::string(name) + ":" + std::to_string(line) + ": " + what};
}

// Walks a trace's lines, skipping blank lines and '#' comments; numbers lines from 1 for messages.
class ContentLines {
 public:
  explicit ContentLines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      line = trim(text_.substr(pos_, end - pos_));
      pos_ = end + 1;
      ++number_;
      if (!line.empty() && line.front() != '#') return true;
    }
    return false;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// Shared checks of one parsed sample: finite values, unit quaternion, time order.
Status check_sample(PoseSample& sample, const PoseTrace& trace, std::string_view name, std::size_t line) {
  const auto& p = sample.position_m;
  const auto& q = sample.orientation;
  const std::array<double, 8> values{sample.time_s, p.x, p.y, p.z, q.w, q.x, q.y, q.z};
  if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
    return line_error(name, line, "value is not a finite number");
  }
  const double norm = glm::length(q);
  if (std::abs(norm - 1.0) > 0.01) {
    char text[96];
    std::snprintf(text, sizeof text, "quaternion is not unit length (|q| = %.6g)", norm);
    return line_error(name, line, text);
  }
  sample.orientation = glm::normalize(q);
  if (sample.sensor < 0 || sample.sensor > 15) return line_error(name, line, "sensor must be 0 to 15");
  if (!trace.samples.empty() && sample.time_s < trace.samples.back().time_s) {
    return line_error(name, line,
                      "time goes backwards (t = " + std::to_string(sample.time_s) + " after " +
                          std::to_string(trace.samples.back().time_s) + ")");
  }
  return {};
}

Result<PoseTrace> parse_csv(std::string_view text, std::string_view name) {
  PoseTrace trace;
  std::size_t columns = 0;  // 0 until the header line is seen
  ContentLines lines(text);
  std::string_view line;
  while (lines.next(line)) {
    const std::size_t line_number = lines.number();
    if (columns == 0) {
      std::string header(line);
      header.erase(std::remove(header.begin(), header.end(), ' '), header.end());
      if (header == kCsvColumns) {
        columns = 8;
      } else if (header == kCsvColumnsWithSensor) {
        columns = 10;
      } else {
        return line_error(name, line_number,
                          "expected the header line \"" + std::string(kCsvColumns) +
                              "\" (optionally followed by "
                              ",sensor,faults), got \"" +
                              header + "\"");
      }
      continue;
    }
    std::array<double, 10> values{};
    std::size_t count = 0;
    std::size_t field_start = 0;
    while (field_start <= line.size()) {
      const std::size_t comma = std::min(line.find(',', field_start), line.size());
      const std::string_view field = trim(line.substr(field_start, comma - field_start));
      if (count == values.size()) {
        ++count;
        break;
      }
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
      if (field.empty() || ec != std::errc{} || ptr != field.data() + field.size()) {
        return line_error(
            name, line_number,
            "field " + std::to_string(count + 1) + " is not a number: \"" + std::string(field) + "\"");
      }
      values[count++] = value;
      field_start = comma + 1;
    }
    if (count != columns) {
      return line_error(name, line_number,
                        "expected " + std::to_string(columns) + " fields, got " + std::to_string(count) +
                            (count < columns ? " (truncated line?)" : ""));
    }
    PoseSample sample;
    sample.time_s = values[0];
    sample.position_m = {values[1], values[2], values[3]};
    sample.orientation = glm::dquat{values[4], values[5], values[6], values[7]};
    if (columns == 10) {
      if (values[8] != std::floor(values[8]) || values[9] < 0 || values[9] != std::floor(values[9])) {
        return line_error(name, line_number, "sensor and faults must be whole numbers");
      }
      // Beyond int (uint64) a conversion is undefined: such a sensor is refused by check_sample(),
      // such a count saturates.
      sample.sensor = values[8] >= 0 && values[8] <= 0x7fffffff ? static_cast<int>(values[8]) : -1;
      sample.fault_count = values[9] < 0x1p64 ? static_cast<std::uint64_t>(values[9]) : UINT64_MAX;
    }
    if (Status s = check_sample(sample, trace, name, line_number); !s) return s.error();
    trace.samples.push_back(sample);
  }
  if (columns == 0) return Error{std::string(name) + ": no header line \"" + std::string(kCsvColumns) + "\""};
  if (trace.samples.empty()) return Error{std::string(name) + ": the trace has no samples"};
  return trace;
}

Result<PoseTrace> parse_json_lines(std::string_view text, std::string_view name) {
  PoseTrace trace;
  ContentLines lines(text);
  std::string_view line;
  while (lines.next(line)) {
    const std::size_t line_number = lines.number();
    Result<nlohmann::json> parsed = platform::parse_json_text(line, "line");
    if (!parsed) {
      // "line:1:7: malformed JSON: why" for the line alone: keep the column, name the file.
      const std::string& why = parsed.error().message;
      if (why.starts_with("line:1:")) {
        return line_error(name, line_number, "not a JSON object (truncated line?): column " + why.substr(7));
      }
      return line_error(name, line_number, why.starts_with("line: ") ? why.substr(6) : why);
    }
    nlohmann::json object = std::move(parsed).value();
    try {
      if (!object.is_object()) return line_error(name, line_number, "expected a JSON object");
      PoseSample sample;
      if (!object.contains("t") || !object["t"].is_number()) {
        return line_error(name, line_number, "\"t\" must be a number (seconds)");
      }
      sample.time_s = object["t"].get<double>();
      const auto numbers = [&](const char* key, std::size_t n, double* out) -> Status {
        if (!object.contains(key) || !object[key].is_array() || object[key].size() != n ||
            !std::all_of(object[key].begin(), object[key].end(),
                         [](const nlohmann::json& v) { return v.is_number(); })) {
          std::string what = "\"";
          what += key;
          what += "\" must be an array of " + std::to_string(n) + " numbers";
          return line_error(name, line_number, what);
        }
        for (std::size_t i = 0; i < n; ++i) out[i] = object[key][i].get<double>();
        return {};
      };
      std::array<double, 3> p{};
      std::array<double, 4> q{};
      if (Status s = numbers("position", 3, p.data()); !s) return s.error();
      if (Status s = numbers("quaternion", 4, q.data()); !s) return s.error();
      sample.position_m = {p[0], p[1], p[2]};
      sample.orientation = glm::dquat{q[0], q[1], q[2], q[3]};
      if (object.contains("sensor")) {
        if (!object["sensor"].is_number_integer())
          return line_error(name, line_number, "\"sensor\" must be an integer");
        sample.sensor = object["sensor"].get<int>();
      }
      if (object.contains("faults")) {
        if (!object["faults"].is_number_unsigned()) {
          return line_error(name, line_number, "\"faults\" must be a non-negative integer");
        }
        sample.fault_count = object["faults"].get<std::uint64_t>();
      }
      if (Status s = check_sample(sample, trace, name, line_number); !s) return s.error();
      trace.samples.push_back(sample);
    } catch (const nlohmann::json::exception& e) {
      return line_error(name, line_number, e.what());
    }
  }
  if (trace.samples.empty()) return Error{std::string(name) + ": the trace has no samples"};
  return trace;
}

void append_number(std::string& out, const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value == 0.0 ? 0.0 : value);  // no "-0"
  out += text;
}

/// A JSON array "[a, b, c]" of numbers in one format.
void append_number_array(std::string& out, const char* format, std::initializer_list<double> values) {
  out += '[';
  bool first = true;
  for (const double value : values) {
    if (!first) out += ", ";
    append_number(out, format, value);
    first = false;
  }
  out += ']';
}

}  // namespace

Result<TraceFormat> trace_format_for_path(std::string_view path) {
  if (ends_with(path, ".csv")) return TraceFormat::csv;
  if (ends_with(path, ".jsonl") || ends_with(path, ".json") || ends_with(path, ".ndjson")) {
    return TraceFormat::json_lines;
  }
  return Error{std::string(path) + ": unknown trace format (use a .csv or .jsonl file name)"};
}

PoseSample PoseTrace::sample_at(double t, int sensor) const {
  const PoseSample* before = nullptr;
  const PoseSample* after = nullptr;
  // Traces are short (minutes at 100 Hz); binary search on time, then walk to the right sensor.
  const auto first_after = std::upper_bound(samples.begin(), samples.end(), t,
                                            [](double v, const PoseSample& s) { return v < s.time_s; });
  for (auto it = first_after; it != samples.begin();) {
    --it;
    if (it->sensor == sensor) {
      before = &*it;
      break;
    }
  }
  for (auto it = first_after; it != samples.end(); ++it) {
    if (it->sensor == sensor) {
      after = &*it;
      break;
    }
  }
  if (before == nullptr && after == nullptr) return PoseSample{t, {}, {}, sensor, 0};
  if (before == nullptr || after == nullptr || after->time_s <= before->time_s) {
    PoseSample held = before != nullptr ? *before : *after;
    held.time_s = t;
    return held;
  }
  const double u = (t - before->time_s) / (after->time_s - before->time_s);
  PoseSample mixed = *before;
  mixed.time_s = t;
  mixed.position_m = glm::mix(before->position_m, after->position_m, u);
  mixed.orientation = glm::normalize(glm::slerp(before->orientation, after->orientation, u));
  return mixed;
}

Result<PoseTrace> parse_trace(std::string_view text, std::string_view name) {
  ContentLines lines(text);
  std::string_view line;
  if (lines.next(line)) return line.front() == '{' ? parse_json_lines(text, name) : parse_csv(text, name);
  return Error{std::string(name) + ": the trace is empty"};
}

Result<PoseTrace> load_trace(const std::string& path) {
  Result<std::string> text = platform::read_file(path, "trace file", platform::kMaxTraceFileBytes);
  if (!text) return text.error();
  return parse_trace(*text, path);
}

std::string format_sample_json(const PoseSample& sample, double t) {
  const EulerDegrees euler = euler_from_orientation(sample.orientation);
  const glm::dquat q = sample.orientation.w < 0.0 ? -sample.orientation : sample.orientation;
  std::string out;
  out.reserve(200);
  out += "{\"t\": ";
  append_number(out, "%.6f", t);
  out += ", \"position\": ";
  append_number_array(out, "%.6f", {sample.position_m.x, sample.position_m.y, sample.position_m.z});
  out += ", \"euler_deg\": ";
  append_number_array(out, "%.4f", {euler.azimuth, euler.elevation, euler.roll});
  out += ", \"quaternion\": ";
  append_number_array(out, "%.7f", {q.w, q.x, q.y, q.z});
  out += ", \"faults\": " + std::to_string(sample.fault_count);
  if (sample.sensor != 0) out += ", \"sensor\": " + std::to_string(sample.sensor);
  out += "}";
  return out;
}

std::string format_sample_csv(const PoseSample& sample, double t) {
  const glm::dquat q = sample.orientation.w < 0.0 ? -sample.orientation : sample.orientation;
  char text[256];
  std::snprintf(text, sizeof text, "%.6f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f,%.7f,%d,%llu", t, sample.position_m.x,
                sample.position_m.y, sample.position_m.z, q.w, q.x, q.y, q.z, sample.sensor,
                static_cast<unsigned long long>(sample.fault_count));
  return text;
}

std::string csv_trace_header() {
  return "# gazelight head trace: t [s], position x y z [m] (x right, y up, z back), orientation quaternion\n"
         "# w x y z (body to tracker frame), sensor index, cumulative fault count. See docs/tracking.md.\n" +
         std::string(kCsvColumnsWithSensor) + "\n";
}

TraceWriter::TraceWriter(platform::OutputFile file, TraceFormat format)
    : file_(std::move(file)), format_(format) {}

Result<TraceWriter> TraceWriter::create(const std::string& path, TraceFormat format) {
  // A recording cut short keeps PATH.partial for inspection rather than pretend it is complete.
  Result<platform::OutputFile> file = platform::OutputFile::open(path, /*keep_partial=*/true);
  if (!file) return file.error();
  TraceWriter writer(std::move(file).value(), format);
  if (format == TraceFormat::csv) {
    if (Status s = writer.file_.write(csv_trace_header()); !s) return s.error();
  }
  return writer;
}

Status TraceWriter::append(const PoseSample& sample, double t) {
  if (!open_) return Error{file_.path() + ": trace writer is closed"};
  std::string line =
      format_ == TraceFormat::csv ? format_sample_csv(sample, t) : format_sample_json(sample, t);
  line += '\n';
  return file_.write(line);
}

Status TraceWriter::finish() {
  if (!open_) return Error{file_.path() + ": trace writer is closed"};
  open_ = false;
  return file_.commit();
}

Status save_trace(const PoseTrace& trace, const std::string& path, TraceFormat format) {
  auto writer = TraceWriter::create(path, format);
  if (!writer) return writer.error();
  for (const PoseSample& sample : trace.samples) {
    if (Status s = writer->append(sample, sample.time_s); !s) return s;
  }
  return writer->finish();
}

}  // namespace gazelight::hmd::tracking
