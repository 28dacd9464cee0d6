#include "framework/fields.hpp"

namespace tlsph {

const char* fieldTypeName(FieldType type) {
  switch (type) {
    case FieldType::Scalar: return "scalar";
    case FieldType::Vector: return "vector";
    case FieldType::Tensor: return "tensor";
    case FieldType::Integer: return "integer";
  }
  return "?";
}

std::string FieldStore::declaredList() const {
  std::string s;
  for (const auto& n : order_) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace tlsph
