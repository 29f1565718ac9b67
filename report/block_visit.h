// The walk over a document's blocks that every renderer shares: each block handed, in order, to
// the renderer's visitor of the block kinds.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "report/document.h"

namespace codelevel::report {

// Appends each of `blocks` to `out`, `before` first, as the visitor `Renderer{out}` writes it.
template <typename Renderer>
void visit_blocks(const std::vector<doc::Block>& blocks, std::string& out,
                  std::string_view before) {
  for (const doc::Block& b : blocks) {
    out += before;
    std::visit(Renderer{out}, static_cast<const doc::Block::variant&>(b));
  }
}

}  // namespace codelevel::report
