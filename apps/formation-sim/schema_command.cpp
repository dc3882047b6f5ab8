#include "schema_command.hpp"

#include <iostream>

#include "formation/io/scenario_schema.hpp"

namespace formation {

int schema_command() {
  std::cout << scenario_schema::schema_markdown() << std::flush;
  return std::cout ? 0 : 3;
}

}  // namespace formation
