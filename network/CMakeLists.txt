# granet::network — the contact network of a packing (contacts, rattlers, fabric, stress).
# The Tpetra matrix assembly (G, local stiffness, K) joins this module with the moduli issue;
# its headers stay out of the ones listed here.
granet_add_module(NAME network
  SOURCES
    src/contact_network.cpp
    src/state_summary.cpp
  PUBLIC_DEPS granet::core)
