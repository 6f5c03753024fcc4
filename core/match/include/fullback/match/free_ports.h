#pragma once
// Free UDP ports for a match's server on a node shared with other tasks: the server needs
// three in a row (player, trainer, online coach).

namespace fullback::match {

/// A port p in [first, first + 10 * span) with p, p+1, p+2 free for UDP on this machine,
/// looked for from first + 10 * (seed % span) on in steps of 10; -1 when none is free.
/// The ports are free when looked at: another program may take them before the server does.
int find_free_port_triple(int first, unsigned seed, int span = 1000);

}  // namespace fullback::match
