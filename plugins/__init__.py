"""Built-in mpsframe components, registered through the ``mpsframe`` entry points exactly as a
third-party plugin is (see ``pyproject.toml``)."""
