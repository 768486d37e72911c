#include "scene/reader.hpp"
