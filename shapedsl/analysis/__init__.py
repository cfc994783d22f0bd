"""Facts about the IR: type inference (``typeinfer``) over one lattice of types (``lattice``),
the interface contract of library functions (``contract``) and definite assignment (``bound``).

Every backend reads its types from here; nothing here runs user code.
"""
