// SPDX-License-Identifier: MIT
#pragma once
/// An ensemble of independent runs ("cases": a model, a record, a scale, settings), each run
/// to its end on one thread, each result stored in its own file the moment the case ends.
///
///     std::vector<edem::ensemble::case_spec> cases = ...;      // id (file name) + key
///     edem::ensemble::run_options o;
///     o.dir = "out/cases";
///     o.threads = 2;
///     auto outcomes = edem::ensemble::run(cases, [&](std::size_t k) {
///       edem::ensemble::row r;                                 // build and run case k
///       r.add("peak_drift_rad", ...).add("collapsed", 1);
///       return r;
///     }, o);
///
/// **Generic.** What a case is lives in the caller's callable `row run(std::size_t index)`:
/// the runner knows only the case's id and key and the row of named values it returns, so
/// the same runner serves a 2-D wall and a 3-D house. The callable is called concurrently
/// from several threads: it must build its own model and share nothing mutable. A model
/// built inside it runs on that one thread (models are serial unless set_threads() is
/// called), so a case gives the same bits whatever runs beside it.
///
/// **Files.** Case k's result goes to `dir/<id>.case`, written atomically
/// (io/atomic_file.hpp): a killed or preempted run loses only the cases in flight, and the
/// directory always holds complete results only. A case whose file exists with the same key
/// is not run again (`case_state::reused`); a file of the same id but another key (another
/// wall, record or setting under the same name) is refused with an error naming it, never
/// silently reused. A case whose callable throws is `failed`: no file is written, the error
/// is kept, the other cases go on, and the next run tries it again.
///
/// **Parallel.** `threads` workers take the next case to run from a shared counter (dynamic
/// load balancing: cases differ wildly in length). ensemble/mpi.hpp spreads the same cases
/// over MPI ranks; `run_options::first/last` select a range of cases for a job array.
///
/// Uses std::thread: link Threads::Threads (CMake) where the platform needs it.

#include "../detail/format.hpp"
#include "../detail/require.hpp"
#include "../io/atomic_file.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace edem::ensemble {

/// The shortest text that reads back as the same double (std::to_chars), as rows store
/// numbers; "" for NaN (a missing value in CSV); infinities as "inf" / "-inf".
[[nodiscard]] inline std::string number_text(double v) {
  if (std::isnan(v)) return {};
  return edem::detail::format_double(v);
}

namespace detail {

/// Value text: no separator, quote or line break (rows are written as CSV lines).
inline bool plain_text(std::string_view s) {
  return s.find_first_of(",\"\r\n") == std::string_view::npos;
}

/// Column name: letters, digits and '_', not empty.
inline bool column_name(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

/// Case id (a file name stem): letters, digits, '_', '-', '.', not starting with '.'.
inline bool id_text(std::string_view s) {
  if (s.empty() || s.size() > 200 || s.front() == '.') return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

inline std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = s.find(sep, start);
    out.emplace_back(
        s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

inline std::string join(const std::vector<std::string>& v, char sep) {
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k) out += sep;
    out += v[k];
  }
  return out;
}

}  // namespace detail

/// One result: named values in order, as text. Numbers are stored in the shortest form that
/// reads back as the same double, so rows compare bit for bit as text.
class row {
 public:
  row& add(std::string name, double value) { return put(std::move(name), number_text(value)); }
  template <std::integral T>
  requires(!std::same_as<T, bool> && !std::same_as<T, char>) row& add(std::string name, T value) {
    return put(std::move(name), std::to_string(value));
  }
  row& add(std::string name, bool value) { return put(std::move(name), value ? "1" : "0"); }
  row& add(std::string name, std::string value) { return put(std::move(name), std::move(value)); }
  row& add(std::string name, const char* value) { return put(std::move(name), std::string(value)); }

  [[nodiscard]] const std::vector<std::string>& names() const { return m_names; }
  [[nodiscard]] const std::vector<std::string>& values() const { return m_values; }
  [[nodiscard]] std::size_t size() const { return m_names.size(); }
  [[nodiscard]] bool empty() const { return m_names.empty(); }

  /// The value of column `name` as text; nullptr if there is no such column.
  [[nodiscard]] const std::string* find(std::string_view name) const {
    for (std::size_t k = 0; k < m_names.size(); ++k)
      if (m_names[k] == name) return &m_values[k];
    return nullptr;
  }
  /// The value of column `name` as a number (NaN for an empty value). Throws
  /// std::invalid_argument naming the column if it is missing or not a number.
  [[nodiscard]] double number(std::string_view name) const {
    const std::string* v = find(name);
    if (!v) throw std::invalid_argument("result row: no column '" + std::string(name) + "'");
    if (v->empty()) return std::numeric_limits<double>::quiet_NaN();
    double x = 0;
    const auto r = std::from_chars(v->data(), v->data() + v->size(), x);
    if (r.ec != std::errc() || r.ptr != v->data() + v->size())
      throw std::invalid_argument("result row: column '" + std::string(name) + "' = '" + *v +
                                  "': expected a number");
    return x;
  }
  /// The value of column `name` as text; throws std::invalid_argument if it is missing.
  [[nodiscard]] const std::string& text(std::string_view name) const {
    const std::string* v = find(name);
    if (!v) throw std::invalid_argument("result row: no column '" + std::string(name) + "'");
    return *v;
  }

  friend bool operator==(const row&, const row&) = default;

 private:
  row& put(std::string name, std::string value) {
    edem::detail::require(detail::column_name(name), "result column name", name,
                          "letters, digits and '_'");
    edem::detail::require(find(name) == nullptr, "result column name", name,
                          "a name not used before in the row");
    edem::detail::require(detail::plain_text(value), "value of result column '" + name + "'", value,
                          "text without ',', '\"' or a line break");
    m_names.push_back(std::move(name));
    m_values.push_back(std::move(value));
    return *this;
  }

  std::vector<std::string> m_names, m_values;
};

/// A case as the runner sees it. `id` names its file (letters, digits, '_', '-', '.'; unique
/// in the ensemble); `key` is everything that defines its result (settings, a fingerprint of
/// the record, the scale, the program's version of the case): a stored result is reused only
/// under the same key. Neither may contain a line break.
struct case_spec {
  std::string id;
  std::string key;
};

enum class case_state {
  pending,   ///< not run (outside the range selected, or not reached)
  finished,  ///< run now, its file written
  reused,    ///< its file was there already (a run before)
  failed,    ///< its callable threw: no file; `error` says why
};

[[nodiscard]] constexpr const char* to_string(case_state s) noexcept {
  switch (s) {
    case case_state::pending:
      return "pending";
    case case_state::finished:
      return "finished";
    case case_state::reused:
      return "reused";
    case case_state::failed:
      return "failed";
  }
  return "?";
}

struct case_outcome {
  case_state state = case_state::pending;
  row result;             ///< finished or reused
  double run_time_s = 0;  ///< s, wall-clock time of the run that produced `result`
  std::string error;      ///< failed
  int rank = 0;           ///< the MPI rank that ran it (ensemble/mpi.hpp; 0 otherwise)
  [[nodiscard]] bool done() const {
    return state == case_state::finished || state == case_state::reused;
  }
};

/// What on_case_end sees: the case that just ended and where the run stands.
struct progress_info {
  std::size_t index = 0;  ///< of the case that ended
  const case_spec* spec = nullptr;
  const case_outcome* outcome = nullptr;
  std::size_t ended = 0;   ///< cases ended in this run (finished or failed)
  std::size_t to_run = 0;  ///< cases this run had to run (selected, not reused)
  std::size_t failed = 0;  ///< of those ended, failed
  std::size_t reused = 0;  ///< selected cases whose file was there already
  double elapsed_s = 0;    ///< s since the run started
  /// s, estimated time to the end: elapsed / ended * (to_run - ended) (the mean pace so
  /// far over all workers; cases of very different length make it rough).
  double eta_s = 0;
};

struct run_options {
  std::filesystem::path dir;  ///< where the case files go (created if missing)
  int threads = 1;            ///< worker threads (>= 1; more than cases to run are not started)
  /// Cases [first, last) are run (job arrays); the others are only collected from their
  /// files. last is clamped to the number of cases.
  std::size_t first = 0;
  std::size_t last = std::numeric_limits<std::size_t>::max();
  /// Called after each case ends (its file written), one call at a time. What it throws
  /// stops the handing out of cases and is rethrown by run() once the workers stopped.
  std::function<void(const progress_info&)> on_case_end;
};

// ---------------------------------------------------------------- case files

inline constexpr std::string_view case_file_magic = "edem ensemble case v1";

[[nodiscard]] inline std::filesystem::path case_file(const std::filesystem::path& dir,
                                                     const case_spec& c) {
  return dir / (c.id + ".case");
}

/// The text of a case file: magic, id, key, run time, columns, values, "end".
[[nodiscard]] inline std::string format_case(const case_spec& c, const row& r, double run_time_s) {
  std::string s(case_file_magic);
  s += "\nid=" + c.id + "\nkey=" + c.key + "\nrun_time_s=" + number_text(run_time_s) +
       "\ncolumns=" + detail::join(r.names(), ',') + "\nvalues=" + detail::join(r.values(), ',') +
       "\nend\n";
  return s;
}

struct stored_case {
  row result;
  double run_time_s = 0;  ///< s
};

/// Reads back format_case's text for `c`. Throws std::runtime_error naming `where` if the
/// text is not a case file, or is one of another case (id or key).
[[nodiscard]] inline stored_case parse_case(std::string_view text, const case_spec& c,
                                            std::string_view where) {
  const auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error("ensemble case file '" + std::string(where) + "': " + what);
  };
  auto lines = detail::split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.size() != 7 || lines[0] != case_file_magic || lines[6] != "end")
    throw fail("not a complete case file (expected 7 lines from '" + std::string(case_file_magic) +
               "' to 'end')");
  const auto field = [&](std::size_t k, std::string_view name) {
    const std::string prefix = std::string(name) + "=";
    if (lines[k].rfind(prefix, 0) != 0)
      throw fail("line " + std::to_string(k + 1) + ": expected '" + prefix + "'");
    return lines[k].substr(prefix.size());
  };
  if (field(1, "id") != c.id)
    throw fail("holds case '" + field(1, "id") + "', expected '" + c.id + "'");
  if (field(2, "key") != c.key)
    throw fail("was written for another case under the same id (key '" + field(2, "key") +
               "', expected '" + c.key +
               "'): use another output directory, or remove the file to run the case again");
  stored_case out;
  const std::string t = field(3, "run_time_s");
  const auto rt = std::from_chars(t.data(), t.data() + t.size(), out.run_time_s);
  if (t.empty() || rt.ec != std::errc() || rt.ptr != t.data() + t.size())
    throw fail("bad run_time_s '" + t + "'");
  const std::string cols = field(4, "columns"), vals = field(5, "values");
  if (!cols.empty() || !vals.empty()) {
    const auto names = detail::split(cols, ','), values = detail::split(vals, ',');
    if (names.size() != values.size())
      throw fail(std::to_string(names.size()) + " columns but " + std::to_string(values.size()) +
                 " values");
    try {
      for (std::size_t k = 0; k < names.size(); ++k) out.result.add(names[k], values[k]);
    } catch (const std::invalid_argument& e) {
      throw fail(e.what());
    }
  }
  return out;
}

/// The stored result of `c` in `dir`, or nothing if it has no file. Throws (parse_case) if
/// the file is of another case or damaged.
[[nodiscard]] inline std::optional<stored_case> read_case(const std::filesystem::path& dir,
                                                          const case_spec& c) {
  const auto file = case_file(dir, c);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::in | std::ios::binary);
  if (!in) throw std::runtime_error("ensemble case file '" + file.string() + "': cannot open it");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_case(text, c, file.string());
}

/// Writes the result of `c` to its file in `dir`, atomically.
inline void write_case(const std::filesystem::path& dir, const case_spec& c, const row& r,
                       double run_time_s) {
  io::write_file_atomic(case_file(dir, c), format_case(c, r, run_time_s));
}

/// Throws std::invalid_argument unless every id is valid and unique and no key has a line
/// break.
inline void validate_cases(const std::vector<case_spec>& cases) {
  std::set<std::string> seen;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& c = cases[k];
    const std::string what = "ensemble case " + std::to_string(k) + " id";
    edem::detail::require(detail::id_text(c.id), what, c.id,
                          "1-200 letters, digits, '_', '-' or '.', not starting with '.'");
    edem::detail::require(seen.insert(c.id).second, what, c.id, "an id no other case has");
    edem::detail::require(c.key.find_first_of("\r\n") == std::string::npos,
                          "ensemble case '" + c.id + "' key", c.key, "text without a line break");
  }
}

/// The outcome of every case as its file says: reused (with the stored result) or pending.
[[nodiscard]] inline std::vector<case_outcome> collect(const std::vector<case_spec>& cases,
                                                       const std::filesystem::path& dir) {
  validate_cases(cases);
  std::vector<case_outcome> out(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (auto s = read_case(dir, cases[k])) {
      out[k].state = case_state::reused;
      out[k].result = std::move(s->result);
      out[k].run_time_s = s->run_time_s;
    }
  }
  return out;
}

// ---------------------------------------------------------------- the run

namespace detail {

/// Runs case k with `fn`, timing it and catching what it throws.
template <class Run>
case_outcome run_one(Run& fn, std::size_t k) {
  case_outcome o;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    o.result = fn(k);
    o.state = case_state::finished;
  } catch (const std::exception& e) {
    o.state = case_state::failed;
    o.error = e.what();
  } catch (...) {
    o.state = case_state::failed;
    o.error = "unknown exception";
  }
  o.run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

/// The shared state of a run: which cases are still to be handed out, the outcomes, the
/// files and the progress calls. Thread-safe; also used by ensemble/mpi.hpp.
class schedule {
 public:
  schedule(const std::vector<case_spec>& cases, const run_options& o)
      : m_cases(&cases), m_options(&o), m_start(std::chrono::steady_clock::now()) {
    edem::detail::require(!o.dir.empty(), "ensemble output directory", o.dir.string(),
                          "a directory name");
    edem::detail::require(o.threads >= 1, "ensemble threads", o.threads, ">= 1");
    const std::size_t last = std::min(o.last, cases.size());
    edem::detail::require(o.first <= last, "ensemble case range first", o.first,
                          "<= last (" + std::to_string(last) + ")");
    io::ensure_directory(o.dir);
    m_outcomes = collect(cases, o.dir);
    for (std::size_t k = o.first; k < last; ++k) {
      if (m_outcomes[k].state == case_state::reused)
        ++m_reused;
      else
        m_todo.push_back(k);
    }
  }

  [[nodiscard]] std::size_t to_run() const { return m_todo.size(); }
  [[nodiscard]] std::size_t reused() const { return m_reused; }

  /// The next case to run, if any.
  std::optional<std::size_t> next() {
    const std::size_t n = m_next.fetch_add(1);
    if (n >= m_todo.size()) return std::nullopt;
    return m_todo[n];
  }

  /// Case k ended with `o`: its file is written (a failure to write fails the case), the
  /// outcome stored, on_case_end called.
  void finish(std::size_t k, case_outcome o) {
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (o.state == case_state::finished) {
      try {
        write_case(m_options->dir, (*m_cases)[k], o.result, o.run_time_s);
      } catch (const std::exception& e) {
        o.state = case_state::failed;
        o.error = std::string("the result could not be stored: ") + e.what();
      }
    }
    if (o.state == case_state::failed) ++m_failed;
    m_outcomes[k] = std::move(o);
    ++m_ended;
    if (m_options->on_case_end) {
      progress_info p;
      p.index = k;
      p.spec = &(*m_cases)[k];
      p.outcome = &m_outcomes[k];
      p.ended = m_ended;
      p.to_run = m_todo.size();
      p.failed = m_failed;
      p.reused = m_reused;
      p.elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
      p.eta_s =
          p.elapsed_s / static_cast<double>(m_ended) * static_cast<double>(p.to_run - m_ended);
      try {
        m_options->on_case_end(p);
      } catch (...) {
        if (!m_error) m_error = std::current_exception();
        m_next.store(m_todo.size());  // hand out nothing more
      }
    }
  }

  /// Rethrows what on_case_end threw, if it did.
  void rethrow() const {
    if (m_error) std::rethrow_exception(m_error);
  }

  /// The outcomes, once every worker has stopped.
  [[nodiscard]] std::vector<case_outcome> take() { return std::move(m_outcomes); }

 private:
  const std::vector<case_spec>* m_cases;
  const run_options* m_options;
  std::chrono::steady_clock::time_point m_start;
  std::vector<case_outcome> m_outcomes;
  std::vector<std::size_t> m_todo;
  std::atomic<std::size_t> m_next{0};
  std::mutex m_mutex;
  std::size_t m_reused = 0, m_ended = 0, m_failed = 0;
  std::exception_ptr m_error;
};

}  // namespace detail

/// Runs the selected cases that have no stored result on `o.threads` threads (see the file
/// comment) and returns every case's outcome, index-aligned with `cases`: finished, reused,
/// failed, or pending (outside the range). `fn(k)` returns case k's row. Throws
/// std::invalid_argument on bad cases or options and std::runtime_error on a case file of
/// another case, before anything is run.
template <class Run>
[[nodiscard]] std::vector<case_outcome> run(const std::vector<case_spec>& cases, Run&& fn,
                                            const run_options& o) {
  detail::schedule s(cases, o);
  const auto worker = [&] {
    while (const auto k = s.next()) s.finish(*k, detail::run_one(fn, *k));
  };
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(o.threads), s.to_run());
  if (n <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(n - 1);
    try {
      for (std::size_t t = 1; t < n; ++t) pool.emplace_back(worker);
    } catch (...) {
      // a thread that could not be started: the ones running and this one do the work
    }
    worker();
    for (auto& t : pool) t.join();
  }
  s.rethrow();
  return s.take();
}

}  // namespace edem::ensemble
