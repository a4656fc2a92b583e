"""The ``urs6`` command: the application layer, above ``controllers`` and ``urs6_pin`` (it may import both)."""
