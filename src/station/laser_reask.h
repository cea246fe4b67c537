// When to ask a server again for the laser's CONF and GEO (issue 15). A real server drops the
// commands that come before the robot exists (it spawns the bot a tick after INIT; `manifold
// sim` with server.spawn_delay_s), so the station's GETCONF / GETGEO right after INIT may never
// be answered while the robot then streams readings, which the decoder holds for the replies
// (StreamDecoder::AwaitingLaserReplies) and releases without the laser's mount after
// StreamDecoder::kMaxHeldScans scans (5 s of a 5 Hz laser). This policy asks again at most
// max_asks times, first_wait_s of sensor time after the first held reading, then each wait
// `backoff` times longer (0.5, 1.5, 3.5 s by default: all before the decoder gives up). The
// clock is the readings' own Time, so it works at any simulator time scale. Pure.
#pragma once

namespace manifold::station {

struct LaserReaskOptions {
  int max_asks = 3;
  double first_wait_s = 0.5;  // sensor time
  double backoff = 2.0;
};

class LaserReask {
 public:
  explicit LaserReask(LaserReaskOptions options = {}) : options_(options) {}

  // One reading at sensor time `reading_s`; `awaiting`: the decoder still waits for the laser's
  // replies. True when the caller should send GETCONF / GETGEO again now. Waiting over (the
  // replies came, the decoder gave up, a new spawn) starts the count again.
  bool Step(bool awaiting, double reading_s);
  // Asks made in the current wait.
  int asked() const { return asked_; }

 private:
  LaserReaskOptions options_;
  bool waiting_ = false;
  double since_s_ = 0.0;  // the first held reading's time
  double next_s_ = 0.0;   // when to ask next
  double wait_s_ = 0.0;   // the current wait
  int asked_ = 0;
};

}  // namespace manifold::station
