// libFuzzer target for the session-log reader (io/session_log.h) and the replay's source over
// it (station/scan_source.h): the input is written to a scratch file and
//   - read with SessionLogReader (header, metadata, records, warnings), each record written
//     back with FormatSessionRecord and parsed again;
//   - opened with station::OpenScanSource, as `manifold replay` does, and drained (the
//     station's StreamDecoder over the records; the SLAM is the intake target's).
// Inputs that do not start with the header get it prepended half of the time (the first byte's
// low bit), so that the fuzzer spends its time past the magic. Sanitizers catch memory and UB
// errors; the properties below abort on logic errors:
//   - a record has a valid robot name, a finite time and a line without CR or LF;
//   - what the reader accepts, the writer writes back to a line that reads the same (the time
//     to the writer's 6 decimals);
//   - line numbers increase; every warning names a line and a reason;
//   - the source's scans are counted and its progress stays within 0..1.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_files.h"
#include "io/session_log.h"
#include "station/scan_source.h"

namespace {

using namespace manifold;

void Check(bool ok) {
  if (!ok) std::abort();
}

void CheckRoundTrip(const io::SessionRecord& rec) {
  auto line = io::FormatSessionRecord(rec.time_s, rec.robot, rec.direction, rec.line);
  Check(line.ok());
  auto again = io::ParseSessionRecord(*line);
  Check(again.ok() && again->robot == rec.robot && again->direction == rec.direction &&
        again->line == rec.line);
  Check(std::abs(again->time_s - rec.time_s) <= 5e-7 + 1e-15 * std::abs(rec.time_s));
}

void ReadRecords(const std::string& path) {
  auto reader = io::SessionLogReader::Open(path);
  if (!reader) {
    Check(!reader.error().what.empty());
    return;
  }
  Check(reader->version() >= 1 && reader->version() <= io::kSessionLogVersion);
  std::size_t last_line = 0;
  while (auto rec = reader->Next()) {
    Check(reader->line_no() > last_line);
    last_line = reader->line_no();
    Check(io::ValidateRobotName(rec->robot).ok());
    Check(std::isfinite(rec->time_s));
    Check(rec->line.find_first_of("\r\n") == std::string::npos);
    CheckRoundTrip(*rec);
  }
  for (const auto& w : reader->warnings()) Check(w.line_no > 0 && !w.what.empty());
}

void DrainSource(const std::string& path) {
  auto source = station::OpenScanSource(path);
  if (!source) {
    Check(!source.error().what.empty());
    return;
  }
  (void)(*source)->RobotOrder();
  std::size_t scans = 0;
  while (auto e = (*source)->Next()) {
    if (std::holds_alternative<station::ScanInput>(*e)) ++scans;
    const double p = (*source)->Progress();
    Check(p >= 0.0 && p <= 1.0);
  }
  Check((*source)->stats().scans == scans);
  (void)(*source)->ReadError();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kHeader = "# manifold-session 1\n";
  if (size > 0 && (data[0] & 1) != 0 && bytes.rfind("# manifold-session", 0) != 0) {
    bytes.insert(0, kHeader);
  }
  const std::string path = fuzz::WriteScratch("session.log", bytes);
  ReadRecords(path);
  DrainSource(path);
  return 0;
}
