# filled by the agents work
