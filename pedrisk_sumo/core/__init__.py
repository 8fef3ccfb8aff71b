"""The pure core: plain frozen data in, decisions out. Never imports a simulator."""
