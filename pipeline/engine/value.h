// A value on a pin: a std::shared_ptr<const T> with its type erased, so the engine can move
// values between stages it knows nothing about. Copying a Value is a refcount bump; whoever holds
// one keeps the thing behind it alive (keep-alive lives with the consumer, the seed's lesson).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace heliograph::engine {

class Value {
public:
    Value() = default;
    template <typename T>
    static Value of(std::shared_ptr<const T> ptr) {
        Value v;
        v.type_ = &typeid(T);
        v.ptr_ = std::move(ptr);
        return v;
    }
    template <typename T>
    static Value make(T value) {
        return of<T>(std::make_shared<const T>(std::move(value)));
    }

    bool empty() const { return ptr_ == nullptr; }
    const std::type_info& type() const { return type_ ? *type_ : typeid(void); }

    // The pointer as T; throws std::logic_error when the pin carries another type (a wiring bug).
    template <typename T>
    std::shared_ptr<const T> get() const {
        if (!ptr_) return nullptr;
        if (*type_ != typeid(T))
            throw std::logic_error(std::string("pin carries ") + type_->name() + ", not " + typeid(T).name());
        return std::static_pointer_cast<const T>(ptr_);
    }

private:
    std::shared_ptr<const void> ptr_;
    const std::type_info* type_ = nullptr;
};

}  // namespace heliograph::engine
