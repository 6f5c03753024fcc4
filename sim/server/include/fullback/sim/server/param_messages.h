#pragma once
// (server_param ...), (player_param ...) and (player_type ...) as rcssserver 19 sends them
// (docs/protocol.md §4-5): alphabetical entries filtered by the client's protocol version, values
// in iostream default format, strings quoted, no spaces between entries.
#include <fullback/sdk/params.h>
#include <fullback/sim/server/text_buffer.h>

namespace fullback::sim::server {

void write_server_param(TextBuffer& out, const ServerParams& p, int version);
/// `seed_used` replaces random_seed: the message carries the seed that generated the types.
void write_player_param(TextBuffer& out, const PlayerParams& p, int seed_used);
/// v19 adds the four noise-rate fields.
void write_player_type(TextBuffer& out, const PlayerType& t, int version);

}  // namespace fullback::sim::server
