#include "harness/store_schema.h"

namespace codelevel::harness {

const char* store_schema_sql() {
  static const char* const kSql =
#include "harness/store_schema.inc"
      ;
  return kSql;
}

}  // namespace codelevel::harness
