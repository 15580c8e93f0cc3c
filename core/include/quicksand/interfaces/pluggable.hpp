#pragma once

namespace quicksand {

/// Base of every family interface: lets the registry hold any model behind one pointer type.
/// It has no data and no behaviour beyond a virtual destructor.
class Pluggable {
 public:
  virtual ~Pluggable() = default;
};

}  // namespace quicksand
