"""The compiled backend: Python source generated from the checked IR (``compiler`` with its
``calls``, ``operators``, ``comprehensions`` and ``segments`` emitters, the specialised entry
``specialise``), its run time (``runtime``) and the call plan of ``Library.call``'s fast lane
(``callplan``).  It runs every ``Library.call``; the interpreter stays the specification.
"""
