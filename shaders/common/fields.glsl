// How a block's field list reads in GLSL. Each uniform or push-constant block that C++ fills
// is defined once, in a *.glsl.h header both languages include, as a list macro
// LIST(FIELD, ARRAY) of FIELD(type, name) and ARRAY(type, name, count); GLSL expands it with
// the two macros below (`uniform Tone { VS_TONE_PARAMS(VS_FIELD, VS_FIELD_ARRAY) } params;`),
// C++ into a struct whose field offsets are checked against std140 (vk/std140_fields.hpp).
#ifndef VS_COMMON_FIELDS_GLSL
#define VS_COMMON_FIELDS_GLSL
#define VS_FIELD(type, name) type name;
#define VS_FIELD_ARRAY(type, name, count) type name[count];
#endif
