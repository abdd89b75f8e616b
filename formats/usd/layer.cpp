#include "formats/usd/layer.h"

namespace heliograph::usd {

std::string Layer::defaultPrim() const {
    std::string s;
    if (const Value* v = meta("defaultPrim")) v->asString(s);
    return s;
}

}  // namespace heliograph::usd
