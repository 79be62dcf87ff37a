#include "flat_yaml.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

struct flat_yaml {
  yaml_document_t document;
  yaml_node_t* root;
};

struct flat_yaml* flat_yaml_parse(const char* text, char* error, int error_size) {
  struct flat_yaml* yaml = calloc(1, sizeof *yaml);
  yaml_parser_t parser;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_string(&parser, (const unsigned char*)text, strlen(text));
  const int loaded = yaml_parser_load(&parser, &yaml->document);
  if (!loaded) snprintf(error, (size_t)error_size, "%s", parser.problem ? parser.problem : "?");
  yaml_parser_delete(&parser);
  if (!loaded) {
    free(yaml);
    return NULL;
  }
  yaml->root = yaml_document_get_root_node(&yaml->document);
  if (yaml->root == NULL || yaml->root->type != YAML_MAPPING_NODE) {
    snprintf(error, (size_t)error_size, "not a YAML mapping");
    flat_yaml_free(yaml);
    return NULL;
  }
  return yaml;
}

void flat_yaml_free(struct flat_yaml* yaml) {
  if (yaml == NULL) return;
  yaml_document_delete(&yaml->document);
  free(yaml);
}

static yaml_node_pair_t* pair_at(const struct flat_yaml* yaml, int index) {
  yaml_node_pair_t* pair = yaml->root->data.mapping.pairs.start + index;
  return pair < yaml->root->data.mapping.pairs.top ? pair : NULL;
}

static const char* scalar_of(const struct flat_yaml* yaml, int node_id) {
  yaml_node_t* node = yaml_document_get_node((yaml_document_t*)&yaml->document, node_id);
  return node != NULL && node->type == YAML_SCALAR_NODE ? (const char*)node->data.scalar.value
                                                        : NULL;
}

const char* flat_yaml_key(const struct flat_yaml* yaml, int index) {
  const yaml_node_pair_t* pair = pair_at(yaml, index);
  return pair ? scalar_of(yaml, pair->key) : NULL;
}

static const yaml_node_pair_t* find(const struct flat_yaml* yaml, const char* key) {
  for (int i = 0; pair_at(yaml, i) != NULL; ++i) {
    const char* name = scalar_of(yaml, pair_at(yaml, i)->key);
    if (name != NULL && strcmp(name, key) == 0) return pair_at(yaml, i);
  }
  return NULL;
}

const char* flat_yaml_scalar(const struct flat_yaml* yaml, const char* key) {
  const yaml_node_pair_t* pair = find(yaml, key);
  return pair ? scalar_of(yaml, pair->value) : NULL;
}

bool flat_yaml_has(const struct flat_yaml* yaml, const char* key) {
  return find(yaml, key) != NULL;
}
