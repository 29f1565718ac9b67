#include "results/store_schema.h"

namespace codelevel::results {

const char* store_schema_sql() {
  static const char* const kSql =
#include "results/store_schema.inc"
      ;
  return kSql;
}

}  // namespace codelevel::results
