/* The scalars of a flat YAML mapping (a block of RunFacts, e.g. "reference" or "controller"),
 * read with libyaml. */
#ifndef INDISIM_FLAT_YAML_H
#define INDISIM_FLAT_YAML_H

#include <stdbool.h>

struct flat_yaml;

/* NULL, with the reason in `error` (size `error_size`), when `text` is not a YAML mapping. */
struct flat_yaml* flat_yaml_parse(const char* text, char* error, int error_size);
void flat_yaml_free(struct flat_yaml* yaml);

/* The scalar at `key`; NULL when absent or not a scalar. */
const char* flat_yaml_scalar(const struct flat_yaml* yaml, const char* key);
/* Whether `key` is present (with any value). */
bool flat_yaml_has(const struct flat_yaml* yaml, const char* key);
/* The keys of the mapping, `index` from 0; NULL past the last. */
const char* flat_yaml_key(const struct flat_yaml* yaml, int index);

#endif
