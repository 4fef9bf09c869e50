// SPDX-License-Identifier: MIT
#pragma once
/// The ensemble runner (ensemble/runner.hpp) over MPI ranks. Only programs built with MPI
/// include this header; the rest of edem never needs MPI.
///
///     int main(int argc, char** argv) {
///       edem::ensemble::mpi::session mpi(argc, argv);           // MPI_Init_thread / Finalize
///       auto outcomes = edem::ensemble::mpi::run(cases, fn, options);  // on every rank
///     }
///
/// **Collective.** Every rank calls run() with the same cases (checked: a hash of the ids
/// and keys must agree on all ranks) and gets every case's outcome back.
///
/// **Dynamic load balancing.** Rank 0 reads the stored results, hands out the cases still to
/// run one at a time to whichever rank asks (a rank asks again when its case ends, so a rank
/// that drew short cases simply gets more), writes each result to its case file as it
/// arrives (so the other ranks need no shared file system) and calls on_case_end. Rank 0
/// also runs cases itself, on a second thread: its main thread does all the MPI calls
/// (MPI_THREAD_FUNNELED is enough) and otherwise sleeps between polls, so on N cores N ranks
/// run N cases. Waiting is done by polling (MPI_Iprobe, then a 1 ms sleep) rather than a
/// blocking receive, which most MPI libraries make spin on a core that a case needs.
///
/// Each rank runs one case at a time (`run_options::threads` is not used: start one rank per
/// core). With one rank, run() is ensemble::run() with `threads` threads.
///
/// **Failures.** A case whose callable throws is reported failed (its message sent to rank
/// 0) and the run goes on. An error of the run itself (bad options, a case file of another
/// case on rank 0) is thrown on every rank, so no rank waits for a partner that gave up.

#ifndef OMPI_SKIP_MPICXX
#define OMPI_SKIP_MPICXX 1  // the C API only (Open MPI's C++ bindings are deprecated)
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <mpi.h>

#include "runner.hpp"

#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace edem::ensemble::mpi {

/// MPI for the lifetime of the object: MPI_Init_thread (MPI_THREAD_FUNNELED) unless MPI is
/// already initialised, MPI_Finalize at the end if it initialised it.
class session {
 public:
  session(int& argc, char**& argv) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = 0;
      if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init_thread failed");
      m_owner = true;
      m_provided = provided;
    } else {
      MPI_Query_thread(&m_provided);
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
  }
  session(const session&) = delete;
  session& operator=(const session&) = delete;
  ~session() {
    if (!m_owner) return;
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
  }

  [[nodiscard]] int rank() const { return m_rank; }
  [[nodiscard]] int size() const { return m_size; }
  /// The thread support MPI gave (MPI_THREAD_SINGLE ... MPI_THREAD_MULTIPLE).
  [[nodiscard]] int thread_support() const { return m_provided; }
  /// Ends every rank of the job (MPI_Abort), e.g. after an error on one rank.
  [[noreturn]] void abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);  // MPI_Abort does not return; this satisfies [[noreturn]]
  }

 private:
  bool m_owner = false;
  int m_provided = MPI_THREAD_SINGLE;
  int m_rank = 0, m_size = 1;
};

namespace detail {

enum tag : int { tag_request = 101, tag_work, tag_result, tag_error, tag_outcomes };

/// Length-prefixed fields in a byte string (for messages).
class packer {
 public:
  packer& u64(std::uint64_t v) {
    char b[8];
    for (int k = 0; k < 8; ++k) b[k] = static_cast<char>((v >> (8 * k)) & 0xFFU);
    m_bytes.append(b, 8);
    return *this;
  }
  packer& str(std::string_view s) {
    u64(s.size());
    m_bytes.append(s);
    return *this;
  }
  [[nodiscard]] const std::string& bytes() const { return m_bytes; }

 private:
  std::string m_bytes;
};

class unpacker {
 public:
  explicit unpacker(std::string_view bytes) : m_bytes(bytes) {}
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k)
      v |= static_cast<std::uint64_t>(
               static_cast<unsigned char>(m_bytes[m_at + static_cast<std::size_t>(k)]))
           << (8 * k);
    m_at += 8;
    return v;
  }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s(m_bytes.substr(m_at, static_cast<std::size_t>(n)));
    m_at += static_cast<std::size_t>(n);
    return s;
  }
  [[nodiscard]] bool at_end() const { return m_at == m_bytes.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > m_bytes.size() - m_at) throw std::runtime_error("ensemble MPI message: truncated");
  }
  std::string_view m_bytes;
  std::size_t m_at = 0;
};

inline void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("ensemble MPI: ") + what + " failed");
}

inline void send(const std::string& bytes, int dest, int tag, MPI_Comm comm) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("ensemble MPI: message too long");
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, dest, tag, comm),
        "MPI_Send");
}

/// Waits (polling, see the file comment) for a message from `source` (or MPI_ANY_SOURCE)
/// with `tag` (or MPI_ANY_TAG) and receives it; `status` tells who sent it and with which tag.
inline std::string receive(int source, int tag, MPI_Comm comm, MPI_Status& status) {
  for (;;) {
    int flag = 0;
    check(MPI_Iprobe(source, tag, comm, &flag, &status), "MPI_Iprobe");
    if (flag) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int count = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  std::string bytes(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, comm,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return bytes;
}

inline std::uint64_t fnv1a(std::uint64_t h, std::string_view s) {
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// A hash of the case list (ids, keys, sizes).
inline std::uint64_t cases_hash(const std::vector<case_spec>& cases) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const auto& c : cases) {
    h = fnv1a(h, c.id);
    h = fnv1a(h, std::string_view("\n", 1));
    h = fnv1a(h, c.key);
    h = fnv1a(h, std::string_view("\0", 1));
  }
  return h;
}

/// Rank 0's verdict on a step every rank must pass: "" = go on, else every rank throws it.
inline void agree(std::string error_on_root, int rank, MPI_Comm comm) {
  std::uint64_t n = error_on_root.size();
  check(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, comm), "MPI_Bcast");
  if (n == 0) return;
  std::string msg = rank == 0 ? error_on_root : std::string(static_cast<std::size_t>(n), '\0');
  check(MPI_Bcast(msg.data(), static_cast<int>(n), MPI_CHAR, 0, comm), "MPI_Bcast");
  throw std::runtime_error(rank == 0 ? msg : "rank 0 stopped the ensemble: " + msg);
}

inline std::string pack_outcomes(const std::vector<case_spec>& cases,
                                 const std::vector<case_outcome>& out) {
  packer p;
  p.u64(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto& o = out[k];
    p.u64(static_cast<std::uint64_t>(o.state));
    p.str(o.done() ? format_case(cases[k], o.result, o.run_time_s) : std::string());
    p.str(o.error);
  }
  return p.bytes();
}

inline std::vector<case_outcome> unpack_outcomes(const std::vector<case_spec>& cases,
                                                 std::string_view bytes) {
  unpacker u(bytes);
  if (u.u64() != cases.size())
    throw std::runtime_error("ensemble MPI: outcome count differs from the cases'");
  std::vector<case_outcome> out(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto state = u.u64();
    if (state > static_cast<std::uint64_t>(case_state::failed))
      throw std::runtime_error("ensemble MPI: bad state");
    out[k].state = static_cast<case_state>(state);
    const std::string text = u.str();
    if (out[k].done()) {
      auto s = parse_case(text, cases[k], "(message from rank 0)");
      out[k].result = std::move(s.result);
      out[k].run_time_s = s.run_time_s;
    }
    out[k].error = u.str();
  }
  if (!u.at_end()) throw std::runtime_error("ensemble MPI: trailing bytes in the outcomes");
  return out;
}

}  // namespace detail

/// Runs the cases over the ranks of `comm` (see the file comment); collective. Returns every
/// case's outcome on every rank.
template <class Run>
[[nodiscard]] std::vector<case_outcome> run(const std::vector<case_spec>& cases, Run&& fn,
                                            const run_options& o,
                                            MPI_Comm user_comm = MPI_COMM_WORLD) {
  // a communicator of its own, so that no message of the caller's is taken for one of ours
  struct own_comm {
    MPI_Comm c = MPI_COMM_NULL;
    explicit own_comm(MPI_Comm from) { detail::check(MPI_Comm_dup(from, &c), "MPI_Comm_dup"); }
    own_comm(const own_comm&) = delete;
    own_comm& operator=(const own_comm&) = delete;
    ~own_comm() { MPI_Comm_free(&c); }
  } own(user_comm);
  const MPI_Comm comm = own.c;
  int rank = 0, size = 1;
  detail::check(MPI_Comm_rank(comm, &rank), "MPI_Comm_rank");
  detail::check(MPI_Comm_size(comm, &size), "MPI_Comm_size");

  // the same cases on every rank (else results would be filed under the wrong case)
  std::string error;
  try {
    validate_cases(cases);
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::uint64_t h = error.empty() ? detail::cases_hash(cases) : 0, lo = h, hi = h;
  detail::check(MPI_Allreduce(&h, &lo, 1, MPI_UINT64_T, MPI_MIN, comm), "MPI_Allreduce");
  detail::check(MPI_Allreduce(&h, &hi, 1, MPI_UINT64_T, MPI_MAX, comm), "MPI_Allreduce");
  if (lo != hi || !error.empty())
    throw std::runtime_error("ensemble MPI: the ranks were given different or invalid case lists" +
                             (error.empty() ? std::string() : ": " + error));

  if (size == 1) return ensemble::run(cases, fn, o);

  if (rank != 0) {
    MPI_Status st;
    detail::agree({}, rank, comm);
    detail::send({}, 0, detail::tag_request, comm);
    for (;;) {
      const std::string msg = detail::receive(0, detail::tag_work, comm, st);
      detail::unpacker u(msg);
      const std::uint64_t k = u.u64();
      if (k == std::numeric_limits<std::uint64_t>::max()) break;
      if (k >= cases.size())
        throw std::runtime_error("ensemble MPI: rank 0 sent a case index out of range");
      const auto idx = static_cast<std::size_t>(k);
      const case_outcome out = ensemble::detail::run_one(fn, idx);
      detail::packer p;
      p.u64(k).str(ensemble::number_text(out.run_time_s));
      if (out.state == case_state::finished) {
        p.str(format_case(cases[idx], out.result, out.run_time_s));
        detail::send(p.bytes(), 0, detail::tag_result, comm);
      } else {
        p.str(out.error);
        detail::send(p.bytes(), 0, detail::tag_error, comm);
      }
    }
    const std::string all = detail::receive(0, detail::tag_outcomes, comm, st);
    return detail::unpack_outcomes(cases, all);
  }

  // rank 0
  std::optional<ensemble::detail::schedule> s;
  try {
    s.emplace(cases, o);
  } catch (const std::exception& e) {
    error = e.what();
    if (error.empty()) error = "error";
  }
  detail::agree(error, rank, comm);

  std::thread local([&] {
    while (const auto k = s->next()) s->finish(*k, ensemble::detail::run_one(fn, *k));
  });
  int active = size - 1;
  try {
    while (active > 0) {
      MPI_Status st;
      const std::string msg = detail::receive(MPI_ANY_SOURCE, MPI_ANY_TAG, comm, st);
      const int from = st.MPI_SOURCE;
      if (st.MPI_TAG == detail::tag_result || st.MPI_TAG == detail::tag_error) {
        detail::unpacker u(msg);
        const std::uint64_t k = u.u64();
        if (k >= cases.size())
          throw std::runtime_error("ensemble MPI: a rank sent a case index out of range");
        const auto idx = static_cast<std::size_t>(k);
        case_outcome out;
        out.rank = from;
        const std::string t = u.str();
        std::from_chars(t.data(), t.data() + t.size(), out.run_time_s);
        if (st.MPI_TAG == detail::tag_result) {
          auto stored =
              parse_case(u.str(), cases[idx], "(result from rank " + std::to_string(from) + ")");
          out.state = case_state::finished;
          out.result = std::move(stored.result);
        } else {
          out.state = case_state::failed;
          out.error = u.str() + " (on rank " + std::to_string(from) + ")";
        }
        s->finish(idx, std::move(out));
      } else if (st.MPI_TAG != detail::tag_request) {
        throw std::runtime_error("ensemble MPI: unexpected message tag " +
                                 std::to_string(st.MPI_TAG));
      }
      const auto next = s->next();
      detail::packer p;
      p.u64(next ? static_cast<std::uint64_t>(*next) : std::numeric_limits<std::uint64_t>::max());
      detail::send(p.bytes(), from, detail::tag_work, comm);
      if (!next) --active;
    }
  } catch (...) {
    // the protocol itself broke: the other ranks cannot be told anything reliable
    local.join();
    throw;
  }
  local.join();
  std::vector<case_outcome> out = s->take();
  const std::string all = detail::pack_outcomes(cases, out);
  for (int r = 1; r < size; ++r) detail::send(all, r, detail::tag_outcomes, comm);
  s->rethrow();  // what on_case_end threw, once the other ranks are released
  return out;
}

}  // namespace edem::ensemble::mpi
