namespace gazelight::scene {}
