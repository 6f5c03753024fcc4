#pragma once
// Self localisation from one see message: face and position together, by Gauss-Newton on
// every identified landmark's distance and direction and on the seen line's direction.
// Each flag's true distance lies in the interval of distance_interval.h and each direction
// within +-0.5 deg, so each residual is weighted by the spread of that interval. An optional
// prior (the dead-reckoned estimate) is fused in when it agrees with the sighting.
#include <fullback/protocol/messages.h>
#include <fullback/sdk/geom/vector2.h>

namespace fullback::world {

struct SelfPrior {
  bool has_pos = false;
  Vec2 pos;              ///< own-team frame
  double pos_var = 1e6;  ///< per-axis variance, m^2
  bool has_face = false;
  double face = 0;       ///< own-team frame, degrees
  double face_var = 1e6; ///< deg^2
};

struct SelfEstimate {
  bool ok = false;
  Vec2 pos;
  double face = 0;
  double pos_var = 0;    ///< per-axis variance (mean of the two), m^2
  double face_var = 0;   ///< deg^2
  int landmarks_used = 0;
  bool used_prior = false;
};

/// `side_sign` is +1 for the left team, -1 for the right (landmarks are mirrored into the
/// own-team frame). `quantize_step_l` is the server's log step for landmarks (0.01).
SelfEstimate localize_self(const protocol::SeeMessage& see, int side_sign, double quantize_step_l,
                           const SelfPrior& prior);

}  // namespace fullback::world
