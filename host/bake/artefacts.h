// What the stages of one bake hand each other: each stage's typed result, stored by its type. A
// stage reads the results it needs by type (get<MeshedScene>()) and adds its own (put), so a new
// stage needs no field in a shared struct and no change to the stages around it. A result asked for
// before any stage made it is a sequencing error in the code, reported with the stage and the type.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>

namespace radbake::bake {

class Artefacts {
 public:
  // Stores `value` as the result of type T, replacing an earlier one (a stage that refines another
  // stage's result, a finer mesh say, puts its own in its place).
  template <class T>
  T& put(T value) {
    auto stored = std::make_shared<T>(std::move(value));  // shared_ptr<void> keeps T's destructor
    T& ref = *stored;
    store_[std::type_index(typeid(T))] = std::move(stored);
    return ref;
  }

  template <class T>
  bool has() const {
    return store_.count(std::type_index(typeid(T))) != 0;
  }

  // Throws std::logic_error naming the type when no stage has made it yet.
  template <class T>
  const T& get() const {
    return *static_cast<const T*>(slot_of(typeid(T)));
  }
  template <class T>
  T& get_mutable() {
    return *static_cast<T*>(slot_of(typeid(T)));
  }

 private:
  // The slot's pointer is a T's: put<T> is the only writer of the slot keyed by typeid(T).
  void* slot_of(const std::type_info& type) const {
    const auto it = store_.find(std::type_index(type));
    if (it == store_.end()) throw std::logic_error(std::string("bake stage input not made by an earlier stage: ") + type.name());
    return it->second.get();
  }
  std::map<std::type_index, std::shared_ptr<void>> store_;
};

}  // namespace radbake::bake
