// Fixture for check_layers.py: the floor above. Never compiled.
#pragma once
