// The connection of an open Store, for the results layer's own SQL (status, digests, merge,
// export/import, stored rows, rates) and for tests that inspect a store's tables. Nothing outside
// results/ and tests/ includes this header.
#pragma once

#include <mutex>

#include "results/sqlite.h"
#include "results/store.h"

namespace codelevel::results {

// The store's connection (hold store_mutex() while using it from several threads).
const Db& store_connection(const Store& store);

// The mutex serializing use of the store's connection.
std::mutex& store_mutex(const Store& store);

}  // namespace codelevel::results
