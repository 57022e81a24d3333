# Installed by the scaffolding helper: headers, library, export set, config files.
