sections: [
